# An example backend built out of tree against an installed dwmpc:
#   cmake -S <this folder> -B build -DCMAKE_PREFIX_PATH=<dwmpc prefix> && cmake --build build
# gives build/libdwmpc_backend_dense_example.so; put its folder on DWMPC_PLUGIN_PATH.
cmake_minimum_required(VERSION 3.25)
project(dwmpc_backend_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(dwmpc REQUIRED)
dwmpc_add_backend(dense_example dense_example_solver.cpp)
