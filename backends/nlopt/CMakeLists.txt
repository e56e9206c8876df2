find_package(NLopt REQUIRED)

dwmpc_backend(nlopt SOURCES nlopt_solver.cpp LIBRARIES NLopt::nlopt)
