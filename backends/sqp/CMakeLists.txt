find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)

add_library(dwmpc_sqp STATIC sqp_solver.cpp)
set_target_properties(dwmpc_sqp PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(dwmpc_sqp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(dwmpc_sqp PUBLIC dwmpc_core PRIVATE ${CHOLMOD_LIBRARY})

dwmpc_add_backend(sqp plugin.cpp)
target_link_libraries(dwmpc_backend_sqp PRIVATE dwmpc_sqp)
set_target_properties(dwmpc_backend_sqp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DWMPC_PLUGIN_OUTPUT_DIR})
install(TARGETS dwmpc_backend_sqp LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/dwmpc/plugins)
