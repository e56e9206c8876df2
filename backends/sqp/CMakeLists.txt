find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

add_library(dwmpc_sqp STATIC sqp_solver.cpp)
target_include_directories(dwmpc_sqp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(dwmpc_sqp PUBLIC dwmpc_core PRIVATE ${CHOLMOD_LIBRARY})
