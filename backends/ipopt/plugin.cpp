// The Ipopt backend as a plugin.
#include <dwmpc/plugin.hpp>

#include "ipopt_solver.hpp"

DWMPC_REGISTER_BACKEND(dwmpc::ipopt::IpoptSolver, "ipopt")
