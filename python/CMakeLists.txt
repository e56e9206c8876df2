# The Python module `dwmpc` (pybind11 from Debian's pybind11-dev), built into
# build/python and installed where Debian's python3 finds it.
# NumPy and pytest come from Debian's python3-* packages: Debian's interpreter unless the
# caller names another (-DPython3_EXECUTABLE=...), whatever python3 comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (minutes of linking for no measurable gain here).
pybind11_add_module(dwmpc_python MODULE NO_EXTRAS
  src/module.cpp
  src/model_bindings.cpp
  src/problem_bindings.cpp
  src/simulator_bindings.cpp
  src/distributed_bindings.cpp
  src/mpc_bindings.cpp
  src/config_dicts.cpp)
set_target_properties(dwmpc_python PROPERTIES
  OUTPUT_NAME dwmpc
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(dwmpc_python PRIVATE dwmpc_core dwmpc_subsystems dwmpc_mujoco tomlplusplus::tomlplusplus)
# Solvers come from the backend plugins: build them with the module.
add_dependencies(dwmpc_python dwmpc_backend_sqp dwmpc_backend_ipopt dwmpc_backend_nlopt)
# Relative to the install prefix: /usr/local/lib/python3.X/dist-packages is on Debian's
# python3 path; an install into another prefix stays inside it.
set(DWMPC_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the Python module, under the prefix")
install(TARGETS dwmpc_python LIBRARY DESTINATION ${DWMPC_PYTHON_INSTALL_DIR})

if(DWMPC_BUILD_TESTS)
  foreach(test model problem mpc examples)
    add_test(NAME python.${test}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${test}.py)
    set_tests_properties(python.${test} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DWMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR};DWMPC_CLI=$<TARGET_FILE:dwmpc>"
      TIMEOUT 600)
  endforeach()
endif()
