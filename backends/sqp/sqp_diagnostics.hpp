#pragma once
// What print_level 3 adds to an iteration's line: how accurately the step solves the
// linearised constraints, and where the iterate violates its constraints most.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

void printStepAccuracy(const SqpWorkspace& ws);

}  // namespace dwmpc::sqp
