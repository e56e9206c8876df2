#include <algorithm>
#include <dwmpc/util/strings.hpp>
#include <numeric>

namespace dwmpc {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closestNames(const std::string& name, const std::vector<std::string>& candidates,
                         std::size_t count) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) scored.emplace_back(editDistance(name, c), c);
  std::sort(scored.begin(), scored.end());
  std::string out;
  for (std::size_t i = 0; i < std::min(count, scored.size()); ++i) {
    if (!out.empty()) out += ", ";
    out += "'" + scored[i].second + "'";
  }
  return out;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

int longestPrefixMatch(const std::vector<std::string>& prefixes, const std::string& name) {
  int best = -1;
  for (std::size_t i = 0; i < prefixes.size(); ++i)
    if (name.compare(0, prefixes[i].size(), prefixes[i]) == 0 &&
        (best < 0 || prefixes[i].size() > prefixes[static_cast<std::size_t>(best)].size()))
      best = static_cast<int>(i);
  return best;
}

}  // namespace dwmpc
