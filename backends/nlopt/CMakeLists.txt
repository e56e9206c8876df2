find_package(NLopt REQUIRED)

add_library(dwmpc_nlopt STATIC nlopt_solver.cpp)
set_target_properties(dwmpc_nlopt PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(dwmpc_nlopt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dwmpc_nlopt PUBLIC dwmpc_core PRIVATE NLopt::nlopt)

dwmpc_add_backend(nlopt plugin.cpp)
target_link_libraries(dwmpc_backend_nlopt PRIVATE dwmpc_nlopt)
set_target_properties(dwmpc_backend_nlopt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DWMPC_PLUGIN_OUTPUT_DIR})
install(TARGETS dwmpc_backend_nlopt LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/dwmpc/plugins)
