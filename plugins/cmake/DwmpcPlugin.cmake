# dwmpc_add_backend(<name> <sources>...)
# Builds the backend plugin libdwmpc_backend_<name>.so: a MODULE library that links
# dwmpc::core and exports only the plugin entry points. Works in dwmpc's own tree and in
# a third party's project after find_package(dwmpc).
function(dwmpc_add_backend name)
  set(target dwmpc_backend_${name})
  add_library(${target} MODULE ${ARGN})
  if(TARGET dwmpc::core)
    target_link_libraries(${target} PRIVATE dwmpc::core)
  else()
    target_link_libraries(${target} PRIVATE dwmpc_core)
  endif()
  if(TARGET dwmpc::plugin)
    target_link_libraries(${target} PRIVATE dwmpc::plugin)
  elseif(TARGET dwmpc_plugin)
    target_link_libraries(${target} PRIVATE dwmpc_plugin)
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "lib" OUTPUT_NAME dwmpc_backend_${name}
                                             CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()
