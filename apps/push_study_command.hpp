#pragma once
// `dwmpc study pushes`: the largest push each MPC survives, per direction, over seeds.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addPushStudy(CLI::App* study);

}  // namespace dwmpc::app
