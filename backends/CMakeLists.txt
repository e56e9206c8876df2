# NLP backends. Each is a static library (for tests and benchmarks) plus a plugin module
# that the registry loads at run time, installed next to the other plugins.

# dwmpc_backend(<name> SOURCES <solver sources> LIBRARIES <private libraries>)
# makes dwmpc_<name> (static) and the plugin dwmpc_backend_<name> from plugin.cpp.
function(dwmpc_backend name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(dwmpc_${name} STATIC ${ARG_SOURCES})
  set_target_properties(dwmpc_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(dwmpc_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dwmpc_${name} PUBLIC dwmpc_core PRIVATE ${ARG_LIBRARIES})
  dwmpc_add_backend(${name} plugin.cpp)
  target_link_libraries(dwmpc_backend_${name} PRIVATE dwmpc_${name})
  set_target_properties(dwmpc_backend_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DWMPC_PLUGIN_OUTPUT_DIR})
  install(TARGETS dwmpc_backend_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/dwmpc/plugins)
endfunction()

add_subdirectory(sqp)
add_subdirectory(ipopt)
add_subdirectory(nlopt)
