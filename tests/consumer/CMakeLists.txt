# A third-party project that uses an installed dwmpc through find_package.
cmake_minimum_required(VERSION 3.25)
project(dwmpc_consumer LANGUAGES CXX)
find_package(dwmpc REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dwmpc::core)
