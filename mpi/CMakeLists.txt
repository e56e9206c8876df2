# dwmpc_mpi: the consensus engine's subsystems in separate processes (ConsensusTransport
# over OpenMPI). Apart from dwmpc_subsystems so that the distributed layer builds and
# links without MPI; the command line links it.
add_library(dwmpc_mpi SHARED src/mpi_transport.cpp)
add_library(dwmpc::mpi ALIAS dwmpc_mpi)
set_target_properties(dwmpc_mpi PROPERTIES EXPORT_NAME mpi OUTPUT_NAME dwmpc_mpi)
target_include_directories(dwmpc_mpi PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dwmpc_mpi PUBLIC dwmpc_subsystems PRIVATE MPI::MPI_CXX)
install(TARGETS dwmpc_mpi EXPORT dwmpcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
