# The plugin SDK: a header-only target with the entry-point macro, and the CMake helper.
add_library(dwmpc_plugin INTERFACE)
add_library(dwmpc::plugin ALIAS dwmpc_plugin)
set_target_properties(dwmpc_plugin PROPERTIES EXPORT_NAME plugin)
target_include_directories(dwmpc_plugin INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(dwmpc_plugin INTERFACE dwmpc_core)
install(TARGETS dwmpc_plugin EXPORT dwmpcTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES cmake/DwmpcPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dwmpc)
install(DIRECTORY example/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dwmpc/plugin-example)
