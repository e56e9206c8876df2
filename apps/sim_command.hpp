#pragma once
// `dwmpc sim`: one closed-loop run of a scenario in MuJoCo, with CSV log and summary.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addSimCommand(CLI::App& app);

}  // namespace dwmpc::app
