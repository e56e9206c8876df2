find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

dwmpc_backend(sqp SOURCES sqp_solver.cpp LIBRARIES ${CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(dwmpc_sqp PRIVATE ${CHOLMOD_INCLUDE_DIR})
