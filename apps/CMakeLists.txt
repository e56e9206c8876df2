add_executable(dwmpc main.cpp model_commands.cpp solve_command.cpp compare_command.cpp solver_setup.cpp)
target_compile_definitions(dwmpc PRIVATE DWMPC_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_suite.py")
add_dependencies(dwmpc dwmpc_backend_sqp dwmpc_backend_ipopt dwmpc_backend_nlopt)  # backends are plugins
target_link_libraries(dwmpc PRIVATE dwmpc_core dwmpc_mujoco CLI11::CLI11 spdlog::spdlog)
install(TARGETS dwmpc EXPORT dwmpcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
