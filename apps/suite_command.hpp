#pragma once
// `dwmpc suite`: seeded Monte Carlo of a closed-loop scenario, distributed against
// centralised, with a summary table and the paper's figures.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addSuiteCommand(CLI::App& app);

}  // namespace dwmpc::app
