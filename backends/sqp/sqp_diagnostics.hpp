#pragma once
// The backend's diagnostic lines (print_level), to the sink the user set; and what
// print_level 3 adds to an iteration's line: how accurately the step solves the
// linearised constraints, and where the iterate violates its constraints most.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

void printStepAccuracy(const SqpWorkspace& ws);

/// One diagnostic line, printf-style, to the workspace's sink (stdout when it has none).
void diagnostic(const SqpWorkspace& ws, const char* format, ...) __attribute__((format(printf, 2, 3)));

}  // namespace dwmpc::sqp
