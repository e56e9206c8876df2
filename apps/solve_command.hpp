#pragma once
// `dwmpc solve`: build a problem from TOML, solve it with a backend, report.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addSolveCommand(CLI::App& app);

}  // namespace dwmpc::app
