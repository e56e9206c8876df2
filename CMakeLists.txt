cmake_minimum_required(VERSION 3.25)
project(dwmpc VERSION 0.1.0 LANGUAGES CXX)

# Distributed whole-body MPC for legged robots. Debian 12 packages only.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DWMPC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DWMPC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DWMPC_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(DWMPC_AVX2 "Use AVX2 and FMA when the building CPU has them" ON)
option(DWMPC_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)
option(DWMPC_BUILD_PYTHON "Build the Python module (pybind11)" ON)
set(DWMPC_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread")

include(GNUInstallDirs)
# Installed programs and plugins find the installed libraries next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(spdlog REQUIRED)
find_package(mujoco REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
# The consensus engine across processes (dwmpc sim --transport mpi): Debian's OpenMPI.
find_package(MPI REQUIRED COMPONENTS CXX)

add_compile_options(-Wall -Wextra)
if(DWMPC_SANITIZE)
  # Undefined behaviour aborts (no recovery) so that a test fails on it, not just prints.
  add_compile_options(-fsanitize=${DWMPC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DWMPC_SANITIZE})
endif()
if(DWMPC_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DWMPC_NATIVE)
  add_compile_options(-march=native)
elseif(DWMPC_AVX2)
  # AVX2 + FMA roughly halve the dense linear algebra of the solver (Eigen's kernels).
  # Enabled only when the building CPU runs them; turn off for portable packages.
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        DWMPC_CPU_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  if(DWMPC_CPU_HAS_AVX2)
    # Eigen's alignment depends on these flags, so they are part of the ABI: core passes
    # them on to everything that links it (core/CMakeLists.txt), consumers included.
    set(DWMPC_SIMD_FLAGS -mavx2 -mfma)
    # GCC 12 reports -Warray-bounds false positives inside Eigen 3.4's AVX packet loads of
    # 3-vectors (GCC bug 106247 family); the code is correct, so silence only that class.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      add_compile_options(-Wno-array-bounds)
    endif()
  endif()
endif()

set(DWMPC_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/plugins)
include(plugins/cmake/DwmpcPlugin.cmake)
add_subdirectory(core)
add_subdirectory(subsystems)
add_subdirectory(mpi)
add_subdirectory(plugins)
add_subdirectory(backends)
add_subdirectory(apps)

if(DWMPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# Not instrumented: a sanitizer runtime would have to be preloaded into python3.
if(DWMPC_BUILD_PYTHON AND NOT DWMPC_SANITIZE AND NOT DWMPC_BUILD_FUZZERS)
  add_subdirectory(python)
endif()
if(DWMPC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(DWMPC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Package export: find_package(dwmpc) for consumers of an install.
install(EXPORT dwmpcTargets NAMESPACE dwmpc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dwmpc)
configure_package_config_file(cmake/dwmpcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dwmpcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dwmpc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dwmpcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dwmpcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/dwmpcConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dwmpc)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dwmpc/configs)
