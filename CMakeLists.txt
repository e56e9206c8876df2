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

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(spdlog REQUIRED)
find_package(mujoco REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)

add_compile_options(-Wall -Wextra)
if(DWMPC_NATIVE)
  add_compile_options(-march=native)
endif()

set(DWMPC_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/plugins)
include(plugins/cmake/DwmpcPlugin.cmake)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(backends)
add_subdirectory(apps)

if(DWMPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DWMPC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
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
