#pragma once
// `dwmpc model ...`: inspect a URDF, validate it against MuJoCo, write its MJCF.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

/// Registers `model info`, `model check` and `model mjcf` under `app`.
void addModelCommands(CLI::App& app);

}  // namespace dwmpc::app
