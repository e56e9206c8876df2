#pragma once
// Runs one of the project's plotting scripts (scripts/*.py, Debian's python3-matplotlib)
// on an output directory. Plots are a convenience: failure is a warning, not an error.
#include <string>

namespace dwmpc::app {

/// Returns true when the script ran and succeeded.
bool runPlotScript(const std::string& script_name, const std::string& out_dir);

}  // namespace dwmpc::app
