# Installs the build tree into one prefix, moves the prefix elsewhere, and runs a solve and
# a compare from the moved install. LD_DEBUG lists every library the process loads: the
# backends must come from the moved prefix and nothing from the build tree.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/installed
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed")
endif()
file(RENAME ${WORK_DIR}/installed ${WORK_DIR}/moved)
set(prefix ${WORK_DIR}/moved)
set(configs ${prefix}/share/dwmpc/configs)

function(run_installed label)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DWMPC_PLUGIN_PATH LD_DEBUG=libs ${prefix}/bin/dwmpc ${ARGN}
                  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "${label} from the moved install failed (${rc}):\n${out}\n${err}")
  endif()
  string(FIND "${err}" "${BUILD_DIR}/" in_build)
  if(NOT in_build EQUAL -1)
    message(FATAL_ERROR "${label} loaded a file of the build tree ${BUILD_DIR}:\n${err}")
  endif()
  if(NOT err MATCHES "init: ${prefix}/[^\n]*/dwmpc/plugins/libdwmpc_backend_sqp.so")
    message(FATAL_ERROR "${label} did not load the moved install's sqp plugin:\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run_installed("solve" solve --problem ${configs}/problems/quadruped_stand.toml)
if(NOT out MATCHES "status       converged")
  message(FATAL_ERROR "the moved install's solve did not converge:\n${out}")
endif()
run_installed("compare" compare --suite ${configs}/suites/smoke.toml --out ${WORK_DIR}/smoke)
if(NOT out MATCHES "wrote .*time_per_backend.png")
  message(FATAL_ERROR "the moved install's compare drew no figure:\n${out}")
endif()
message(STATUS "moved install: solve converged, compare wrote its tables and figures")
