# What `dwmpc robot init` finds in a URDF and the files it writes (a library: tests use it).
add_library(dwmpc_robot_init STATIC robot_init/robot_anatomy.cpp robot_init/standing_pose.cpp robot_init/init_files.cpp
  robot_init/init_plan.cpp)
target_link_libraries(dwmpc_robot_init PUBLIC dwmpc_core dwmpc_mujoco)
target_include_directories(dwmpc_robot_init PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(dwmpc main.cpp model_commands.cpp solve_command.cpp compare_command.cpp
  study_command.cpp sim_command.cpp suite_command.cpp report_command.cpp closed_loop.cpp run_health.cpp push_study_command.cpp solver_setup.cpp
  plot_script.cpp fault_injection.cpp suite_records.cpp robot_init/robot_init_command.cpp)
target_compile_definitions(dwmpc PRIVATE DWMPC_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts"
  DWMPC_BUILD_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  DWMPC_VERSION="${PROJECT_VERSION}")
add_dependencies(dwmpc dwmpc_backend_sqp dwmpc_backend_ipopt dwmpc_backend_nlopt)  # backends are plugins
target_link_libraries(dwmpc PRIVATE dwmpc_robot_init dwmpc_core dwmpc_subsystems dwmpc_mpi dwmpc_mujoco CLI11::CLI11 spdlog::spdlog)
install(TARGETS dwmpc EXPORT dwmpcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The plot scripts the commands run (found next to the installed executable).
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_closed_loop.py ${PROJECT_SOURCE_DIR}/scripts/plot_convergence.py
  ${PROJECT_SOURCE_DIR}/scripts/plot_suite.py ${PROJECT_SOURCE_DIR}/scripts/plot_pushes.py DESTINATION ${CMAKE_INSTALL_DATADIR}/dwmpc/scripts)
