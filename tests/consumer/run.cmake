# Installs the build tree into a scratch prefix, then, against that install only:
# 1. configures, builds and runs a consumer project (find_package(dwmpc));
# 2. builds the example backend plugin out of tree and solves a problem with it through
#    the installed dwmpc, which was not rebuilt ("drop in a new plugin .so").
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed")
endif()
# The commands' plot scripts come with the install (found next to bin/).
foreach(script plot_closed_loop.py plot_convergence.py plot_suite.py)
  if(NOT EXISTS ${WORK_DIR}/prefix/share/dwmpc/scripts/${script})
    message(FATAL_ERROR "the install lacks share/dwmpc/scripts/${script}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer ${WORK_DIR}/prefix/share/dwmpc/configs/robots/quadruped.urdf
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the consumer failed")
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -S ${PLUGIN_SOURCE_DIR} -B ${WORK_DIR}/plugin
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the example plugin failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/plugin RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the example plugin failed")
endif()
execute_process(COMMAND ${WORK_DIR}/prefix/bin/dwmpc solve
                        --problem ${WORK_DIR}/prefix/share/dwmpc/configs/problems/quadruped_stand.toml
                        --backend dense_example --plugin-path ${WORK_DIR}/plugin
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc OR NOT out MATCHES "backend      dense_example" OR NOT out MATCHES "status       converged")
  message(FATAL_ERROR "the out-of-tree plugin did not load and solve")
endif()
