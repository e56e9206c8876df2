#pragma once
// printf-style formatting into a string of whatever length the figures need: a diverged
// run's figures (a torque of 1e300 Nm printed with %f is 300 digits) must come out whole,
// never cut off inside a fixed buffer (which made invalid JSON and truncated summaries).

#include <cstdio>
#include <string>

namespace dwmpc::app {

template <typename... Values>
std::string formatText(const char* format, Values... values) {
  const int n = std::snprintf(nullptr, 0, format, values...);
  if (n <= 0) return {};
  std::string text(static_cast<std::size_t>(n), '\0');
  std::snprintf(text.data(), text.size() + 1, format, values...);
  return text;
}

}  // namespace dwmpc::app
