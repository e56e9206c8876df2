// The NLopt SLSQP backend as a plugin.
#include <dwmpc/plugin.hpp>

#include "nlopt_solver.hpp"

DWMPC_REGISTER_BACKEND(dwmpc::nlopt_backend::NloptSlsqpSolver, "nlopt")
