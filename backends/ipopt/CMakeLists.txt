find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

dwmpc_backend(ipopt SOURCES ipopt_solver.cpp LIBRARIES PkgConfig::IPOPT)
