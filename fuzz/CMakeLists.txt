# libFuzzer harnesses for the input readers (clang only: -DDWMPC_BUILD_FUZZERS=ON with
# CMAKE_CXX_COMPILER=clang++). scripts/test_fuzz.sh builds and runs each for a bounded time
# on the seed corpora of configs/ and tests/data.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DWMPC_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(target fuzz_urdf fuzz_problem fuzz_split fuzz_scenario fuzz_srdf_mesh)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dwmpc_core dwmpc_subsystems spdlog::spdlog)
  target_compile_definitions(${target} PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
