# dwmpc_subsystems: a whole-body problem plus a split definition -> local problems,
# their backends and the consensus engine.
add_library(dwmpc_subsystems SHARED src/distributed_problem.cpp)
add_library(dwmpc::subsystems ALIAS dwmpc_subsystems)
set_target_properties(dwmpc_subsystems PROPERTIES EXPORT_NAME subsystems OUTPUT_NAME dwmpc_subsystems)
target_include_directories(dwmpc_subsystems PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dwmpc_subsystems PUBLIC dwmpc_core)
install(TARGETS dwmpc_subsystems EXPORT dwmpcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
