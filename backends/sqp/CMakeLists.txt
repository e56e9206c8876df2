find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

dwmpc_backend(sqp SOURCES sqp_solver.cpp sqp_settings.cpp library_threads.cpp schur_factor.cpp condensed_kkt.cpp step_flops.cpp
  interior_point.cpp optimality.cpp filter_line_search.cpp rti_linearisation.cpp sqp_diagnostics.cpp
  LIBRARIES ${CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS})
target_include_directories(dwmpc_sqp PRIVATE ${CHOLMOD_INCLUDE_DIR})
