#pragma once
// The progress bar of long commands (compare, study, suite): "[#####     ] 3/10  text".
#include <string>

namespace dwmpc::app {

/// The bar for done of total, `width` characters wide.
inline std::string progressBar(int done, int total, int width = 30) {
  const int filled = total > 0 ? width * done / total : width;
  return "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "] " + std::to_string(done) +
         "/" + std::to_string(total);
}

}  // namespace dwmpc::app
