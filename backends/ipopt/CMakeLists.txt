find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(dwmpc_ipopt STATIC ipopt_solver.cpp)
set_target_properties(dwmpc_ipopt PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(dwmpc_ipopt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dwmpc_ipopt PUBLIC dwmpc_core PRIVATE PkgConfig::IPOPT)

dwmpc_add_backend(ipopt plugin.cpp)
target_link_libraries(dwmpc_backend_ipopt PRIVATE dwmpc_ipopt)
set_target_properties(dwmpc_backend_ipopt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DWMPC_PLUGIN_OUTPUT_DIR})
install(TARGETS dwmpc_backend_ipopt LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/dwmpc/plugins)
