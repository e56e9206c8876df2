#pragma once
// `dwmpc robot init`: from a URDF (and its SRDF) every file the other commands need.
#include <CLI/CLI.hpp>

namespace dwmpc::app {

void addRobotCommands(CLI::App& app);

}  // namespace dwmpc::app
