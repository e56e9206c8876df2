#pragma once
// The headline lines of a command's result (study convergence, sim): printed, and kept as
// the Markdown list of its summary.md, which `dwmpc report` quotes.
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "text_format.hpp"

namespace dwmpc::app {

/// A figure for a summary, "-" when there is none (NaN: no sample, e.g. a run that ended
/// before the first measured second).
inline std::string figure(double x, const char* format = "%.3f") {
  if (!std::isfinite(x)) return "-";
  return formatText(format, x);
}

class SummaryLines {
 public:
  /// One line, printf-formatted; a line that starts with spaces continues the one before.
  template <typename... Values>
  void add(const char* format, Values... values) {
    lines_.push_back(formatText(format, values...));
  }
  void print() const {
    for (const std::string& line : lines_) std::printf("%s\n", line.c_str());
  }
  void writeMarkdown(std::ostream& out) const {
    for (const std::string& line : lines_)
      out << (line.rfind(' ', 0) == 0 ? "  " + line.substr(line.find_first_not_of(' ')) : "- " + line)
          << "\n";
  }

 private:
  std::vector<std::string> lines_;
};

}  // namespace dwmpc::app
