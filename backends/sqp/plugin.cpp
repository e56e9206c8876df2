// The sqp backend as a plugin.
#include <dwmpc/plugin.hpp>

#include "sqp_solver.hpp"

DWMPC_REGISTER_BACKEND(dwmpc::sqp::SqpSolver, "sqp")
