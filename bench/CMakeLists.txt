add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE dwmpc_core benchmark::benchmark)
target_compile_definitions(bench_dynamics PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

add_executable(bench_ocp bench_ocp.cpp)
target_link_libraries(bench_ocp PRIVATE dwmpc_core dwmpc_sqp benchmark::benchmark)
target_compile_definitions(bench_ocp PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

add_executable(bench_consensus bench_consensus.cpp)
target_link_libraries(bench_consensus PRIVATE dwmpc_core dwmpc_subsystems dwmpc_sqp benchmark::benchmark)
target_compile_definitions(bench_consensus PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(bench_consensus dwmpc_backend_sqp)

add_executable(bench_mpc_tick bench_mpc_tick.cpp)
target_link_libraries(bench_mpc_tick PRIVATE dwmpc_core dwmpc_subsystems benchmark::benchmark)
target_compile_definitions(bench_mpc_tick PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(bench_mpc_tick dwmpc_backend_sqp)

add_executable(bench_mpi_exchange bench_mpi_exchange.cpp)
target_link_libraries(bench_mpi_exchange PRIVATE dwmpc_core dwmpc_mpi benchmark::benchmark)
target_compile_definitions(bench_mpi_exchange PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
