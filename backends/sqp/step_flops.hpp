#pragma once
// Counts the operations of the last step's linear algebra from the kernel sizes the
// workspace holds (condensed_kkt.cpp and block_tridiagonal_cholesky.hpp run them).

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

StepFlops countStepFlops(const SqpWorkspace& ws);

}  // namespace dwmpc::sqp
