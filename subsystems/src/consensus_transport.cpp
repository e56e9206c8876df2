#include <dwmpc/subsystems/consensus_transport.hpp>

namespace dwmpc {

void PackedMessage::put(const std::string& text) {
  put(static_cast<double>(text.size()));
  const std::size_t words = (text.size() + sizeof(double) - 1) / sizeof(double);
  const std::size_t at = data_.size();
  data_.resize(at + words, 0.0);
  if (!text.empty()) std::memcpy(data_.data() + at, text.data(), text.size());
}

void PackedMessage::need(std::size_t count) const {
  if (read_ + count > data_.size())
    throw std::runtime_error("consensus transport: a message ended after " + std::to_string(data_.size()) +
                             " numbers where more were expected (the processes run different problems?)");
}

double PackedMessage::takeDouble() {
  need(1);
  return data_[read_++];
}

void PackedMessage::take(VecX& x) {
  need(static_cast<std::size_t>(x.size()));
  std::memcpy(x.data(), data_.data() + read_, sizeof(double) * static_cast<std::size_t>(x.size()));
  read_ += static_cast<std::size_t>(x.size());
}

std::string PackedMessage::takeString() {
  const double count = takeDouble();
  if (!(count >= 0.0 && count < 1e9))
    throw std::runtime_error("consensus transport: a malformed text in a message");
  const auto size = static_cast<std::size_t>(count);
  const std::size_t words = (size + sizeof(double) - 1) / sizeof(double);
  need(words);
  std::string text(size, '\0');
  if (size > 0) std::memcpy(text.data(), data_.data() + read_, size);
  read_ += words;
  return text;
}

}  // namespace dwmpc
