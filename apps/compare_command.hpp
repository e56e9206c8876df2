#pragma once
// `dwmpc compare`: a solver comparison suite (problem x backend) with tables and plots.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addCompareCommand(CLI::App& app);

}  // namespace dwmpc::app
