#pragma once
// The progress bar of long commands (compare, study, suite): "[#####     ] 3/10  text".
#include <unistd.h>

#include <cstdio>
#include <string>

namespace dwmpc::app {

/// The bar for done of total, `width` characters wide.
inline std::string progressBar(int done, int total, int width = 30) {
  const int filled = total > 0 ? width * done / total : width;
  return "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "] " + std::to_string(done) +
         "/" + std::to_string(total);
}

/// Whether a log (not a terminal) gets the line for `done` of `total`: about `lines`
/// evenly spaced ones and the last, given the one printed before (`last_printed`, 0 for none).
inline bool progressLineDue(int done, int total, int last_printed, int lines = 20) {
  if (done >= total || last_printed <= 0) return true;
  return static_cast<long>(done) * lines / total != static_cast<long>(last_printed) * lines / total;
}

/// Progress of a long command on standard output. On a terminal each update overwrites
/// the last; in a log (a file, a pipe, CI) updates are lines of their own, at most about
/// 20, where carriage returns would leave every update on one long line.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(int total) : total_(total), terminal_(isatty(fileno(stdout)) != 0) {}
  ~ProgressPrinter() { finish(); }
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  /// The bar for `done` of the total, followed by `text`.
  void update(int done, const std::string& text) {
    const std::string line = progressBar(done, total_) + "  " + text;
    if (terminal_) {
      // Pad to the last line's length: a shorter line must not leave its tail visible.
      const std::size_t pad = line.size() < width_ ? width_ - line.size() : 0;
      std::printf("\r%s%s", line.c_str(), std::string(pad, ' ').c_str());
      width_ = line.size();
      open_ = true;
    } else if (progressLineDue(done, total_, last_printed_)) {
      std::printf("%s\n", line.c_str());
      last_printed_ = done;
    }
    std::fflush(stdout);
  }
  /// Ends the terminal's bar line (once; the destructor calls it too).
  void finish() {
    if (open_) std::printf("\n");
    open_ = false;
  }

 private:
  int total_;
  bool terminal_;
  bool open_ = false;
  std::size_t width_ = 0;
  int last_printed_ = 0;
};

}  // namespace dwmpc::app
