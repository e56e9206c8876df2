#pragma once
// `dwmpc study convergence`: the paper's residual figure over randomized initial states
// and warm starts, with CSV tables and a PNG.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addStudyCommand(CLI::App& app);

}  // namespace dwmpc::app
