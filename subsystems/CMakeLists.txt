# dwmpc_subsystems: the distributed layer above core. Split and scenario configuration, a
# whole-body problem plus a split -> local problems and their backends, the consensus
# ADMM engine, the MPC controller and the joint-level loop it feeds. Core includes nothing
# from here.
add_library(dwmpc_subsystems SHARED
  src/split_config.cpp
  src/scenario_config.cpp
  src/distributed_problem.cpp
  src/worker_pool.cpp
  src/consensus_terms.cpp
  src/consensus_engine.cpp
  src/consensus_sensitivities.cpp
  src/consensus_transport.cpp
  src/measurement_relay.cpp
  src/mpc_controller.cpp
  src/joint_gains.cpp
  src/push_schedule.cpp
  src/scenario_mpc.cpp
)
add_library(dwmpc::subsystems ALIAS dwmpc_subsystems)
set_target_properties(dwmpc_subsystems PROPERTIES EXPORT_NAME subsystems OUTPUT_NAME dwmpc_subsystems)
target_include_directories(dwmpc_subsystems PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dwmpc_subsystems PUBLIC dwmpc_core PRIVATE spdlog::spdlog tomlplusplus::tomlplusplus)
install(TARGETS dwmpc_subsystems EXPORT dwmpcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
