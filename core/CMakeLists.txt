# dwmpc_core: robot model, rigid-body algorithms and their derivatives, model files.
add_library(dwmpc_core SHARED
  src/util_strings.cpp
  src/util_small_dense.cpp
  src/util_input_file.cpp
  src/model/robot_model.cpp
  src/model/foot_sole.cpp
  src/model/robot_data.cpp
  src/model/urdf_checks.cpp
  src/model/xml_guard.cpp
  src/model/urdf_tree.cpp
  src/model/urdf_loader.cpp
  src/model/mjcf_writer.cpp
  src/model/collision_shapes.cpp
  src/model/srdf.cpp
  src/model/mesh_vertices.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/rnea.cpp
  src/algorithms/crba.cpp
  src/algorithms/forward_dynamics.cpp
  src/algorithms/rnea_derivatives.cpp
  src/algorithms/euler_step.cpp
  src/ocp/ocp_problem.cpp
  src/ocp/ocp_dynamics.cpp
  src/ocp/ocp_costs.cpp
  src/ocp/node_evaluation.cpp
  src/ocp/legged_terms.cpp
  src/ocp/joint_limit_terms.cpp
  src/ocp/gait.cpp
  src/ocp/end_effector_path.cpp
  src/solver/flat_nlp.cpp
  src/solver/tangent_nlp.cpp
  src/ocp/trajectory_deviation.cpp
  src/solver/subsystem_solver.cpp
  src/solver/solver_registry.cpp
  src/solver/configured_solver.cpp
  src/config/toml_reader.cpp
  src/config/problem_config.cpp
  src/config/joint_overrides.cpp
)
add_library(dwmpc::core ALIAS dwmpc_core)
target_compile_options(dwmpc_core PUBLIC ${DWMPC_SIMD_FLAGS})
set_target_properties(dwmpc_core PROPERTIES EXPORT_NAME core OUTPUT_NAME dwmpc_core)
target_include_directories(dwmpc_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(dwmpc_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE spdlog::spdlog tomlplusplus::tomlplusplus ${urdfdom_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_definitions(dwmpc_core PRIVATE
  DWMPC_BUILD_PLUGIN_DIR="${DWMPC_PLUGIN_OUTPUT_DIR}"
  DWMPC_BUILD_CORE_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  DWMPC_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/dwmpc/plugins")
target_include_directories(dwmpc_core PRIVATE ${urdfdom_INCLUDE_DIRS})

# dwmpc_mujoco: comparisons against MuJoCo (model check), the simulator, headless pictures
# (EGL off-screen OpenGL, libpng).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
add_library(dwmpc_mujoco SHARED src/mujoco/model_check.cpp src/mujoco/simulator.cpp src/mujoco/renderer.cpp
  src/mujoco/mjcf_validation.cpp src/mujoco/ground_height_check.cpp)
add_library(dwmpc::mujoco ALIAS dwmpc_mujoco)
set_target_properties(dwmpc_mujoco PROPERTIES EXPORT_NAME mujoco OUTPUT_NAME dwmpc_mujoco)
target_link_libraries(dwmpc_mujoco PUBLIC dwmpc_core PRIVATE mujoco::mujoco spdlog::spdlog OpenGL::OpenGL OpenGL::EGL
  PNG::PNG)

install(TARGETS dwmpc_core dwmpc_mujoco EXPORT dwmpcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
