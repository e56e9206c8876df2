include(GoogleTest)

function(dwmpc_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dwmpc_core dwmpc_mujoco GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dwmpc_test(test_spatial)
dwmpc_test(test_small_dense)
dwmpc_test(test_closed_form)
dwmpc_test(test_urdf_loader)
dwmpc_test(test_xml_guard)
dwmpc_test(test_derivatives)
dwmpc_test(test_against_mujoco)
dwmpc_test(test_model_files)
# It interposes malloc, which a sanitizer's runtime owns: not built instrumented.
if(NOT DWMPC_SANITIZE)
  dwmpc_test(test_no_allocation)
  target_link_libraries(test_no_allocation PRIVATE dwmpc_sqp dwmpc_subsystems)
  add_dependencies(test_no_allocation dwmpc_backend_sqp)  # the engine loads the plugin
endif()
dwmpc_test(test_ocp_problem)
dwmpc_test(test_ocp_consensus_terms)
target_link_libraries(test_ocp_consensus_terms PRIVATE dwmpc_subsystems)  # the consensus terms through the node-term hook
dwmpc_test(test_config)
target_link_libraries(test_config PRIVATE dwmpc_subsystems)
dwmpc_test(test_split_config)
target_link_libraries(test_split_config PRIVATE dwmpc_subsystems)
dwmpc_test(test_strings)
dwmpc_test(test_kept_storage)
dwmpc_test(test_renderer)
dwmpc_test(test_joint_gains)
target_link_libraries(test_joint_gains PRIVATE dwmpc_subsystems)
dwmpc_test(test_progress)
dwmpc_test(test_robot_init)
dwmpc_test(test_derivative_oracle)
target_link_libraries(test_robot_init PRIVATE dwmpc_robot_init dwmpc_subsystems)
target_include_directories(test_progress PRIVATE ${PROJECT_SOURCE_DIR}/apps)
dwmpc_test(test_text_format)
dwmpc_test(test_mpc_references)
target_link_libraries(test_mpc_references PRIVATE dwmpc_sqp dwmpc_subsystems)
add_dependencies(test_mpc_references dwmpc_backend_sqp)  # loaded by the registry
target_include_directories(test_text_format PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(test_model_files PRIVATE mujoco::mujoco)

# The layers: core includes nothing above it, backends only the contract.
add_test(NAME architecture.layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})

# The command line as a user runs it.
add_test(NAME cli.model_check_quadruped
  COMMAND dwmpc model check ${PROJECT_SOURCE_DIR}/configs/robots/quadruped.urdf --samples 50)
set_tests_properties(cli.model_check_quadruped PROPERTIES PASS_REGULAR_EXPRESSION "PASSED")
add_test(NAME cli.model_check_json
  COMMAND dwmpc model check ${PROJECT_SOURCE_DIR}/configs/robots/quadruped_arm.urdf --samples 20 --json)
set_tests_properties(cli.model_check_json PROPERTIES PASS_REGULAR_EXPRESSION "\"passed\": true")
# A public robot the project did not write (../shared/reference): the small biped Bolt,
# whose welded feet state an inertia without mass, matches MuJoCo.
set(bolt_urdf ${PROJECT_SOURCE_DIR}/../shared/reference/robots/bolt.urdf)
add_test(NAME cli.model_check_bolt COMMAND dwmpc model check ${bolt_urdf} --samples 100)
set_tests_properties(cli.model_check_bolt PROPERTIES PASS_REGULAR_EXPRESSION "mass matrix M .* ok\n.*bias b .* ok\n.*PASSED")
# model check's contacts: the feet of a legged robot, not every leaf link (B1 has eight
# more: rotors, a camera); from a problem file with --problem.
add_test(NAME cli.model_check_b1_feet
  COMMAND dwmpc model check ${PROJECT_SOURCE_DIR}/../shared/reference/robots/b1.urdf --samples 3)
set_tests_properties(cli.model_check_b1_feet PROPERTIES PASS_REGULAR_EXPRESSION
  "4 contact frames \\(FL_foot, FR_foot, RL_foot, RR_foot\\).*PASSED")
# Warnings (B1's base inertia) go to standard error: --json's standard output stays one
# JSON object.
add_test(NAME cli.model_check_json_with_warnings
  COMMAND sh -c "$<TARGET_FILE:dwmpc> model check ${PROJECT_SOURCE_DIR}/../shared/reference/robots/b1.urdf --samples 2 --json 2>/dev/null | python3 -c 'import json, sys; print(json.load(sys.stdin)[\"passed\"])'")
set_tests_properties(cli.model_check_json_with_warnings PROPERTIES PASS_REGULAR_EXPRESSION "^True")
add_test(NAME cli.model_check_problem_contacts
  COMMAND dwmpc model check ${PROJECT_SOURCE_DIR}/configs/robots/quadruped_arm.urdf --samples 3
    --problem ${PROJECT_SOURCE_DIR}/configs/problems/quadruped_arm_trot.toml)
set_tests_properties(cli.model_check_problem_contacts PROPERTIES PASS_REGULAR_EXPRESSION
  "4 contact frames \\(FL_foot, FR_foot, RL_foot, RR_foot\\).*PASSED")
add_test(NAME cli.model_info
  COMMAND dwmpc model info ${PROJECT_SOURCE_DIR}/configs/robots/quadruped_arm.urdf)
set_tests_properties(cli.model_info PROPERTIES PASS_REGULAR_EXPRESSION "nq = 25   nv = 24   joints = 18")
add_test(NAME cli.missing_file COMMAND dwmpc model check ${CMAKE_CURRENT_BINARY_DIR}/no_such_robot.urdf)
set_tests_properties(cli.missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.bad_urdf_message COMMAND dwmpc model info ${CMAKE_CURRENT_SOURCE_DIR}/data/negative_mass.urdf)
set_tests_properties(cli.bad_urdf_message PROPERTIES
  PASS_REGULAR_EXPRESSION "negative_mass.urdf: link 'pole' <inertial> <mass value=\"-1.0\">: -1 is out of range")
add_test(NAME cli.help COMMAND dwmpc model check --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "--samples")

# find_package(dwmpc) from an install, as a consumer project would.
add_test(NAME install.consumer_and_out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DPLUGIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}/plugins/example
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install.consumer_and_out_of_tree_plugin PROPERTIES TIMEOUT 600)

dwmpc_test(test_sqp)
target_link_libraries(test_sqp PRIVATE dwmpc_sqp dwmpc_subsystems)  # consensus terms as a test cost
dwmpc_test(test_consensus)
target_link_libraries(test_consensus PRIVATE dwmpc_sqp dwmpc_subsystems)
add_dependencies(test_consensus dwmpc_backend_sqp dwmpc_backend_ipopt dwmpc_backend_nlopt)  # loaded by the registry
dwmpc_test(test_suite_records)
target_sources(test_suite_records PRIVATE ${PROJECT_SOURCE_DIR}/apps/suite_records.cpp)
target_include_directories(test_suite_records PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(test_suite_records PRIVATE dwmpc_subsystems)
dwmpc_test(test_run_health)
target_sources(test_run_health PRIVATE ${PROJECT_SOURCE_DIR}/apps/run_health.cpp)
target_include_directories(test_run_health PRIVATE ${PROJECT_SOURCE_DIR}/apps)
dwmpc_test(test_consensus_transport)
target_link_libraries(test_consensus_transport PRIVATE dwmpc_sqp dwmpc_subsystems)
add_dependencies(test_consensus_transport dwmpc_backend_sqp)  # loaded by the registry
dwmpc_test(test_consensus_receding_horizon)
target_link_libraries(test_consensus_receding_horizon PRIVATE dwmpc_sqp dwmpc_subsystems)
add_dependencies(test_consensus_receding_horizon dwmpc_backend_sqp)  # loaded by the registry

# Plugins that misbehave, for the registry's error paths (not on the default search path).
set(DWMPC_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/misbehaving_plugins)
foreach(bad bad_abi throwing)
  dwmpc_add_backend(${bad} plugins/${bad}.cpp)
  set_target_properties(dwmpc_backend_${bad} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DWMPC_TEST_PLUGIN_DIR})
endforeach()
add_library(not_a_plugin MODULE plugins/no_entry_points.cpp)
set_target_properties(not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DWMPC_TEST_PLUGIN_DIR})

# Unloading a plugin whose libraries start threads (CHOLMOD's OpenMP team): dwmpc_core
# alone, so that libgomp can only come with the plugin; exports its idle getloadavg.
add_executable(test_plugin_unload test_plugin_unload.cpp)
target_link_libraries(test_plugin_unload PRIVATE dwmpc_core GTest::gtest_main)
target_compile_definitions(test_plugin_unload PRIVATE DWMPC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
set_target_properties(test_plugin_unload PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(test_plugin_unload dwmpc_backend_sqp)
gtest_discover_tests(test_plugin_unload DISCOVERY_TIMEOUT 60)

dwmpc_test(test_plugins)
add_dependencies(test_plugins dwmpc_backend_sqp dwmpc_backend_bad_abi dwmpc_backend_throwing not_a_plugin)
target_link_libraries(test_plugins PRIVATE dwmpc_plugin dwmpc_sqp)  # the SDK's ABI version; sqp linked in to compare
target_compile_definitions(test_plugins PRIVATE DWMPC_TEST_PLUGIN_DIR="${DWMPC_TEST_PLUGIN_DIR}")

dwmpc_test(test_ipopt)
target_link_libraries(test_ipopt PRIVATE dwmpc_ipopt dwmpc_sqp)

dwmpc_test(test_backends_agree)
add_dependencies(test_backends_agree dwmpc_backend_sqp dwmpc_backend_ipopt dwmpc_backend_nlopt)

# The smoke comparison suite end to end: every backend, tables and plots.
add_test(NAME cli.compare_smoke_suite
  COMMAND dwmpc compare --suite ${PROJECT_SOURCE_DIR}/configs/suites/smoke.toml --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_suite)
set_tests_properties(cli.compare_smoke_suite PROPERTIES FIXTURES_SETUP compare_output
  PASS_REGULAR_EXPRESSION "wrote .*time_per_backend.png" FAIL_REGULAR_EXPRESSION "failed|warning: plots not made")

# A bad backend option in a problem file names the file and the key.
add_test(NAME cli.bad_solver_option
  COMMAND dwmpc solve --problem ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_solver_option.toml)
set_tests_properties(cli.bad_solver_option PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_solver_option.toml: solver.options: .*unknown option 'max_iteration'")

# An infeasible problem: each backend reports a failure, the suite records it and finishes.
add_test(NAME cli.compare_records_infeasible
  COMMAND dwmpc compare --suite ${CMAKE_CURRENT_SOURCE_DIR}/data/infeasible_suite.toml --no-plots
          --out ${CMAKE_CURRENT_BINARY_DIR}/infeasible_suite)
set_tests_properties(cli.compare_records_infeasible PROPERTIES PASS_REGULAR_EXPRESSION "0 of 2 cases converged")

# Distributed solves from the command line.
add_test(NAME cli.solve_split_json
  COMMAND dwmpc solve --problem ${PROJECT_SOURCE_DIR}/configs/problems/quadruped_stand.toml
          --split ${PROJECT_SOURCE_DIR}/configs/splits/quadruped_front_back.toml --json --compare-centralized)
set_tests_properties(cli.solve_split_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"residual_history\": \\[[0-9].*\"max_joint_deviation_rad\"")
add_test(NAME cli.study_convergence
  COMMAND dwmpc study convergence --problem ${PROJECT_SOURCE_DIR}/configs/problems/quadruped_stand.toml
          --split ${PROJECT_SOURCE_DIR}/configs/splits/quadruped_front_back.toml --runs 3 --iterations 10
          --within 10 --out ${CMAKE_CURRENT_BINARY_DIR}/study_convergence)
# Its output is not a terminal here: the progress is a line per run, not one line of
# carriage returns.
set_tests_properties(cli.study_convergence PROPERTIES FIXTURES_SETUP study_output
  PASS_REGULAR_EXPRESSION "\\] 1/3  last[^\r]*\n[^\r]*\\] 2/3  last[^\r]*\n[^\r]*\\] 3/3  last.*wrote .*residual_convergence.png")
add_test(NAME cli.study_within_beyond_iterations
  COMMAND dwmpc study convergence --problem ${PROJECT_SOURCE_DIR}/configs/problems/quadruped_stand.toml
          --split ${PROJECT_SOURCE_DIR}/configs/splits/quadruped_front_back.toml --runs 1 --iterations 10
          --within 20 --out ${CMAKE_CURRENT_BINARY_DIR}/study_within)
set_tests_properties(cli.study_within_beyond_iterations PROPERTIES
  PASS_REGULAR_EXPRESSION "--within: expected at most --iterations \\(10\\)")
# A perturbed start (seed 7) from which the centralised sqp solve used to fail its line
# search (Armijo below phi's round-off): the reference must come from sqp itself.
add_test(NAME cli.study_sqp_reference_from_a_hard_start
  COMMAND dwmpc study convergence --problem ${PROJECT_SOURCE_DIR}/configs/problems/quadruped_trot.toml
          --split ${PROJECT_SOURCE_DIR}/configs/splits/quadruped_front_back.toml --runs 1 --seed 7 --no-plots
          --out ${CMAKE_CURRENT_BINARY_DIR}/study_hard_start)
set_tests_properties(cli.study_sqp_reference_from_a_hard_start PROPERTIES
  PASS_REGULAR_EXPRESSION "1 of the 1 with a centralised reference"
  FAIL_REGULAR_EXPRESSION "by ipopt|centralised reference [A-Za-z ]*failed")

# A short closed-loop run of a shipped scenario, judged on its JSON summary (the 100-run
# suites are studies, not tests).
# Extra arguments after the regex go to `dwmpc sim` (e.g. --split).
function(dwmpc_sim_test name scenario duration pass_regex)
  add_test(NAME cli.${name}
    COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/${scenario}.toml
            --duration ${duration} --json --out ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pass_regex}")
endfunction()
# The scenario's distributed front/back MPC, 0.5 s at 100 Hz: 49 ticks after the first plan,
# each due within the 10 ms period (how many were late depends on the machine: not tested).
# Pushes are a velocity change of the robot: 0.12 m/s over 0.1 s is 29.9 N on its 24.9 kg
# (30.2 kg with the arm: 36.2 N, sim_arm_spiral).
dwmpc_sim_test(sim_short quadruped_trot_push 0.5
  "\"fell\": false.*\"deadline_ms\": 10\\.000, \"deadline_misses\": [0-9]+, .*\"ticks\": 49, \"failed_ticks\": 0.*\"residual_last_fifth_share\": 0\\.[0-9]+, \"fault\": null, \"failures\": \"\", .*\"fall_reason\": \"\", \"push_max_force\": 29\\.9[0-9]*, \"push_duration\": 0\\.100, \"robot_mass\": 24\\.9[0-9]*, \"joints\": \\[{\"name\": \"FL_hip_joint\".*\"force_residual_median\": [1-9]\\.[0-9]+e[-+][0-9]+, \"base_owners\": \\[\"front\", \"hind\"\\]}")
# One subsystem shares no forces: its force residual is zero, not missing.
dwmpc_sim_test(sim_short_centralised quadruped_trot_push 0.2 "\"failed_ticks\": 0.*\"force_residual_median\": 0\\.000e\\+00, \"base_owners\": \\[\"whole_body\"\\]}"
  --split ${PROJECT_SOURCE_DIR}/configs/splits/centralized.toml)
# Pictures rendered headless during a run (EGL, no display).
add_test(NAME cli.sim_snapshot
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml
          --duration 0.1 --snapshots 0.05 --image-size 320x240 --json --out ${CMAKE_CURRENT_BINARY_DIR}/sim_snapshot)
set_tests_properties(cli.sim_snapshot PROPERTIES FIXTURES_SETUP sim_output PASS_REGULAR_EXPRESSION "\"snapshots\": 1,")
add_test(NAME cli.sim_bad_image_size
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml
          --duration 0.1 --snapshots 0.05 --image-size big --out ${CMAKE_CURRENT_BINARY_DIR}/sim_bad_size)
set_tests_properties(cli.sim_bad_image_size PROPERTIES PASS_REGULAR_EXPRESSION "expected WIDTHxHEIGHT")
add_test(NAME cli.sim_bad_scenario COMMAND dwmpc sim --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario.toml)
set_tests_properties(cli.sim_bad_scenario PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_scenario.toml: low_level.kp: expected a number")
add_test(NAME cli.split_unknown_backend
  COMMAND dwmpc solve --problem ${PROJECT_SOURCE_DIR}/configs/problems/quadruped_stand.toml
          --split ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_backend_split.toml)
set_tests_properties(cli.split_unknown_backend PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown_backend_split.toml: subsystems.front.backend: unknown backend 'ipot'; found: .*ipopt.*searched")
add_test(NAME cli.suite_short
  COMMAND dwmpc suite --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml
          --baseline ${PROJECT_SOURCE_DIR}/configs/splits/centralized.toml --runs 1 --duration 0.4
          --out ${CMAKE_CURRENT_BINARY_DIR}/suite_short)
# ... with the ticks over the deadline of the 39 (0.4 s at 100 Hz) and where along the
# horizon the split's subsystems disagree (the centralised MPC has no consensus, so one line).
set_tests_properties(cli.suite_short PROPERTIES FIXTURES_SETUP suite_output PASS_REGULAR_EXPRESSION
  "\\| distributed \\| quadruped_front_back.toml \\| 1 / 1 \\|[^\n]*\\| [0-9]+ / 39 \\|.*residual along the horizon, distributed: its last fifth holds [0-9]+ % of the squared residual.*wrote .*residual_along_horizon.png, phase_plots.png")
# One report from the three outputs above: sections in order, summaries quoted, figures
# copied next to it; and a directory that is no command's output is refused by name.
add_test(NAME cli.report
  COMMAND dwmpc report ${CMAKE_CURRENT_BINARY_DIR}/study_convergence ${CMAKE_CURRENT_BINARY_DIR}/smoke_suite
          ${CMAKE_CURRENT_BINARY_DIR}/suite_short ${CMAKE_CURRENT_BINARY_DIR}/sim_snapshot
          --out ${CMAKE_CURRENT_BINARY_DIR}/report)
set_tests_properties(cli.report PROPERTIES FIXTURES_REQUIRED "study_output;compare_output;suite_output;sim_output"
  FIXTURES_SETUP report_output PASS_REGULAR_EXPRESSION "wrote .*report.md: 4 sections, [0-9]+ figures")
add_test(NAME cli.report_contents
  COMMAND ${CMAKE_COMMAND} -DREPORT_DIR=${CMAKE_CURRENT_BINARY_DIR}/report -P ${CMAKE_CURRENT_SOURCE_DIR}/report_check.cmake)
set_tests_properties(cli.report_contents PROPERTIES FIXTURES_REQUIRED report_output)
add_test(NAME cli.report_not_an_output COMMAND dwmpc report ${CMAKE_CURRENT_SOURCE_DIR}/data --out ${CMAKE_CURRENT_BINARY_DIR}/report_refused)
set_tests_properties(cli.report_not_an_output PROPERTIES
  PASS_REGULAR_EXPRESSION "tests/data: not the output of dwmpc compare, study convergence, suite or sim")
# The quadruped manipulator: the three-way MPC trots and tracks the end-effector spiral
# for 1.5 s, the rms error after the first second below 3 cm (0.0xx with xx < 30).
dwmpc_sim_test(sim_arm_spiral quadruped_arm_spiral 1.5
  "\"fell\": false.*\"failed_ticks\": 0.*\"end_effector_rms_error_m\": 0\\.0[0-2][0-9]*,.*\"push_max_force\": 36\\.[0-9]*, \"push_duration\": 0\\.100, \"robot_mass\": 30\\.[0-9]*,")
# The biped stand-up runs in closed loop (distributed) and reports its figures: the trunk
# has pitched nose-up by more than 0.1 rad 0.7 s in (the pitch ramp starts at 0.5 s).
dwmpc_sim_test(sim_stand_up biped_stand_up 0.7
  "\"fell\": false.*\"max_pitch_rad\": 0\\.[1-9][0-9]*, \"upright_distance_m\": 0")
# The whole stand-up (the scenario's 7 s): up on the hind legs (pitch >= 1.3 rad), then
# >= 0.5 m walked on them without a fall; distributed (about 8 s) and centralised (12 s).
# The distributed run is also healthy, its hind legs alone carrying the base.
set(biped_walks_regex
  "\"fell\": false.*\"max_pitch_rad\": 1\\.(3|4|5)[0-9]*, \"upright_distance_m\": 0\\.[5-9]")
dwmpc_sim_test(sim_biped_walks biped_stand_up 7.0
  "${biped_walks_regex}.*\"healthy\": true.*\"base_owners\": \\[\"hind\"\\]}")
dwmpc_sim_test(sim_biped_walks_centralised biped_stand_up 7.0 "${biped_walks_regex}"
  --split ${PROJECT_SOURCE_DIR}/configs/splits/centralized.toml)

# Push recovery, shortened to one seed: a 2 m/s kick (50 N s on the 24.9 kg quadruped)
# fells both MPCs, so the bisection goes below it; a 0.05 m/s one is survived, and said to
# be the bisection's upper end.
add_test(NAME cli.study_pushes_short
  COMMAND dwmpc study pushes --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml
          --baseline ${PROJECT_SOURCE_DIR}/configs/splits/centralized.toml --seeds 1 --directions 2 --steps 1
          --max-velocity-change 2 --after 1 --out ${CMAKE_CURRENT_BINARY_DIR}/study_pushes_short)
set_tests_properties(cli.study_pushes_short PROPERTIES PASS_REGULAR_EXPRESSION
  "distributed +0 deg: [01]\\.[0-9]+ m/s = [0-9.]+ N s \\([0-9]+ N x 0\\.10 s\\)\n.*distributed +180 deg: [01]\\.[0-9]+ m/s[^\n]*s\\)\n.*centralised +every direction: [01]\\.[0-9]+ m/s.*wrote .*pushes_polar.png")
add_test(NAME cli.study_pushes_upper_end
  COMMAND dwmpc study pushes --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml
          --baseline ${PROJECT_SOURCE_DIR}/configs/splits/centralized.toml --seeds 1 --directions 1 --steps 0
          --max-velocity-change 0.05 --after 0.5 --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/study_pushes_upper_end)
set_tests_properties(cli.study_pushes_upper_end PROPERTIES PASS_REGULAR_EXPRESSION
  "distributed +0 deg: 0\\.050 m/s = 1\\.25 N s \\(12 N x 0\\.10 s\\), the upper end: more may be survived")

# The joint-level loop: gains unstable at the physics step are refused before the run, with
# the joint named; a gain for no joint names the key and the closest joints; a motor too
# weak for the trot (the front-left calf's range cut to 2 Nm in a copy of the MJCF) makes
# the run unhealthy with the joint named, whether or not the robot stays up.
add_test(NAME cli.sim_unstable_gains
  COMMAND dwmpc sim --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/unstable_gains_scenario.toml --duration 0.1
          --out ${CMAKE_CURRENT_BINARY_DIR}/sim_unstable_gains)
set_tests_properties(cli.sim_unstable_gains PROPERTIES PASS_REGULAR_EXPRESSION
  "unstable_gains_scenario.toml: low_level: arm_joint6: kp [0-9.]+, kd 3 are unstable at the physics step 1 ms.*take kd below")
add_test(NAME cli.sim_gain_unknown_joint
  COMMAND dwmpc sim --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_gain_joint_scenario.toml --duration 0.1
          --out ${CMAKE_CURRENT_BINARY_DIR}/sim_gain_unknown_joint)
set_tests_properties(cli.sim_gain_unknown_joint PROPERTIES PASS_REGULAR_EXPRESSION
  "unknown_gain_joint_scenario.toml: low_level.kp.FL_knee: no joint .* \\(closest: .*FL_")
file(READ ${PROJECT_SOURCE_DIR}/configs/robots/quadruped.xml weak_calf_mjcf)
string(REPLACE "joint=\"FL_calf_joint\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-44 44\""
  "joint=\"FL_calf_joint\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-2 2\"" weak_calf_mjcf "${weak_calf_mjcf}")
if(NOT weak_calf_mjcf MATCHES "ctrlrange=\"-2 2\"")
  message(FATAL_ERROR "cli.sim_weak_motor: the FL_calf_joint motor of quadruped.xml was not found")
endif()
set(weak_dir ${CMAKE_CURRENT_BINARY_DIR}/weak_motor)
file(WRITE ${weak_dir}/quadruped_weak_calf.xml "${weak_calf_mjcf}")
file(WRITE ${weak_dir}/scenario.toml "[scenario]
problem = \"${PROJECT_SOURCE_DIR}/configs/problems/quadruped_trot_mpc.toml\"
split = \"${PROJECT_SOURCE_DIR}/configs/splits/quadruped_front_back.toml\"
mjcf = \"quadruped_weak_calf.xml\"
")
add_test(NAME cli.sim_weak_motor
  COMMAND dwmpc sim --scenario ${weak_dir}/scenario.toml --duration 1.0 --json --out ${weak_dir}/out)
set_tests_properties(cli.sim_weak_motor PROPERTIES
  PASS_REGULAR_EXPRESSION "\"healthy\": false, \"verdict\": \"UNHEALTHY: [^\"]*FL_calf_joint at its torque limit \\(2 Nm\\)")

# A problem whose ground height does not put the MJCF's feet on its floor (left at 0 with
# feet of 2.65 cm radius) is refused before the run, with the value to use.
file(READ ${PROJECT_SOURCE_DIR}/configs/problems/quadruped_trot_mpc.toml ground_problem)
string(REPLACE "ground_height = 0.0265" "ground_height = 0.0" ground_problem "${ground_problem}")
string(REPLACE "\"../robots/" "\"${PROJECT_SOURCE_DIR}/configs/robots/" ground_problem "${ground_problem}")
set(ground_dir ${CMAKE_CURRENT_BINARY_DIR}/ground_height)
file(WRITE ${ground_dir}/problem.toml "${ground_problem}")
file(WRITE ${ground_dir}/scenario.toml "[scenario]
problem = \"problem.toml\"
split = \"${PROJECT_SOURCE_DIR}/configs/splits/quadruped_front_back.toml\"
mjcf = \"${PROJECT_SOURCE_DIR}/configs/robots/quadruped.xml\"
")
add_test(NAME cli.sim_ground_height_off
  COMMAND dwmpc sim --scenario ${ground_dir}/scenario.toml --duration 0.1 --out ${ground_dir}/out)
set_tests_properties(cli.sim_ground_height_off PROPERTIES PASS_REGULAR_EXPRESSION
  "problem.toml: robot.ground_height: 0.0000 m puts the lowest foot sphere of .*quadruped.xml 26\\.5 mm into its floor .*try 0\\.0265")

# A relocated install: installed, moved to another prefix, it finds its own plugins and
# plot scripts (none from the build tree), and solves and compares.
# Outside the build tree, so that any file loaded from the build tree shows.
string(MD5 build_tree_hash "${PROJECT_BINARY_DIR}")
add_test(NAME install.relocated
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=/tmp/dwmpc_relocated_${build_tree_hash}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/relocated_install.cmake)
set_tests_properties(install.relocated PROPERTIES TIMEOUT 600)

# Fault injection: a subsystem's backend throws, returns a non-finite iterate, or is late
# at chosen ticks of a 1 s trot; the robot stays up and the summary names the fault and
# what the engine reported (each failed tick keeps the last good plan); a run with failed
# ticks is unhealthy, and says whether they fell in its last second.
dwmpc_sim_test(sim_fault_throw quadruped_trot_push 1.0
  "\"fell\": false.*\"failed_ticks\": 5,.*\"fault\": \"front throws at ticks 30-34\", \"failures\": \"front: exception: injected fault.*\"failed_at_end\": true, \"healthy\": false, \"verdict\": \"UNHEALTHY: 5 failed solver ticks \\(failing in the run's last second\\)"
  --fault front:throw@30-34)
dwmpc_sim_test(sim_fault_nan quadruped_trot_push 1.0
  "\"fell\": false.*\"failed_ticks\": 3,.*\"fault\": \"hind returns nan at ticks 40-42\", \"failures\": \"hind: the solver returned a non-finite iterate\""
  --fault hind:nan@40-42)
# Late by 1.5 periods at ticks 20-22: at least those three ticks pass the deadline.
dwmpc_sim_test(sim_fault_late quadruped_trot_push 1.0
  "\"fell\": false.*\"deadline_misses\": ([3-9]|[1-9][0-9]), .*\"failed_ticks\": 0,.*\"fault\": \"front is late at ticks 20-22\""
  --fault front:late@20-22)
# A simulation that diverges (its state not finite at tick 20) ends the run with that reason
# and an unhealthy verdict, and no figure of the summary is nan.
dwmpc_sim_test(sim_fault_plant_nan quadruped_trot_push 1.0
  "\"fell\": true, \"simulated_s\": 0\\.200,.*\"fault\": \"plant state turns nan at tick 20\",.*\"verdict\": \"UNHEALTHY: ended at 0\\.20 s: [^\"]*not finite.*\"fall_reason\": \"[^\"]*not finite[^\"]*\""
  --fault plant:nan@20)
# ... and MuJoCo's warning of the diverged state goes to the log, not into the JSON on stdout.
set_tests_properties(cli.sim_fault_plant_nan PROPERTIES FAIL_REGULAR_EXPRESSION ": -?nan[,} ];(^|\n)WARNING: ")
add_test(NAME cli.sim_fault_plant_kind
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml --fault plant:throw@3)
set_tests_properties(cli.sim_fault_plant_kind PROPERTIES PASS_REGULAR_EXPRESSION "--fault.*the plant takes only nan")
add_test(NAME cli.sim_fault_bad_spec
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml --fault front:melt@3)
set_tests_properties(cli.sim_fault_bad_spec PROPERTIES PASS_REGULAR_EXPRESSION "--fault.*expected SUBSYSTEM:KIND@TICK")
add_test(NAME cli.sim_fault_unknown_subsystem
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml --duration 0.1
          --fault frnt:throw@3 --out ${CMAKE_CURRENT_BINARY_DIR}/sim_fault_unknown)
set_tests_properties(cli.sim_fault_unknown_subsystem PROPERTIES
  PASS_REGULAR_EXPRESSION "--fault: no subsystem 'frnt' in .*quadruped_front_back.toml \\(closest: 'front'")

# Options are checked with the ranges the files use, and say what was expected.
add_test(NAME cli.sim_duration_nan
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml --duration nan)
set_tests_properties(cli.sim_duration_nan PROPERTIES
  PASS_REGULAR_EXPRESSION "--duration.*'nan': expected a finite number in \\[0.001, 10000\\] seconds")
add_test(NAME cli.suite_duration_huge
  COMMAND dwmpc suite --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml
          --baseline ${PROJECT_SOURCE_DIR}/configs/splits/centralized.toml --duration 1e9)
set_tests_properties(cli.suite_duration_huge PROPERTIES PASS_REGULAR_EXPRESSION "--duration.*'1e9': expected a finite number")
add_test(NAME cli.sim_duration_below_a_tick
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml --duration 0.001
          --out ${CMAKE_CURRENT_BINARY_DIR}/sim_below_tick)
set_tests_properties(cli.sim_duration_below_a_tick PROPERTIES
  PASS_REGULAR_EXPRESSION "duration 0.001000 s is shorter than one MPC period")
add_test(NAME cli.sim_snapshot_past_end
  COMMAND dwmpc sim --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/quadruped_trot_push.toml --duration 0.1
          --snapshots 0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/sim_snapshot_past_end)
set_tests_properties(cli.sim_snapshot_past_end PROPERTIES
  PASS_REGULAR_EXPRESSION "--snapshots: 0.500000 s is past the end of the run \\(0.100000 s\\)")
add_test(NAME cli.mjcf_negative_foot_radius
  COMMAND dwmpc model mjcf ${PROJECT_SOURCE_DIR}/configs/robots/quadruped.urdf --feet FL_foot --foot-radius -1)
set_tests_properties(cli.mjcf_negative_foot_radius PROPERTIES
  PASS_REGULAR_EXPRESSION "--foot-radius.*'-1': expected a finite number in \\[0.0001, 1\\] metres")
add_test(NAME cli.check_zero_samples
  COMMAND dwmpc model check ${PROJECT_SOURCE_DIR}/configs/robots/quadruped.urdf --samples 0)
set_tests_properties(cli.check_zero_samples PROPERTIES
  PASS_REGULAR_EXPRESSION "--samples.*'0': expected an integer in \\[1, 1000000\\]")
add_test(NAME cli.problem_unknown_backend
  COMMAND dwmpc solve --problem ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_backend_problem.toml)
set_tests_properties(cli.problem_unknown_backend PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown_backend_problem.toml: solver.backend: unknown backend 'sqpp'; found: .*sqp")

# `dwmpc robot init` as a user runs it: the shipped quadruped from its URDF and SRDF, then
# one second of the closed loop on the files it wrote, with no edit; a second init into
# the same folder refuses to overwrite them.
set(init_dir ${CMAKE_CURRENT_BINARY_DIR}/robot_init_quadruped)
add_test(NAME cli.robot_init_prepare COMMAND ${CMAKE_COMMAND} -E rm -rf ${init_dir})
set_tests_properties(cli.robot_init_prepare PROPERTIES FIXTURES_SETUP robot_init_clean)
add_test(NAME cli.robot_init
  COMMAND dwmpc robot init ${PROJECT_SOURCE_DIR}/configs/robots/quadruped.urdf
    --srdf ${PROJECT_SOURCE_DIR}/configs/robots/quadruped.srdf --out ${init_dir})
set_tests_properties(cli.robot_init PROPERTIES FIXTURES_REQUIRED robot_init_clean FIXTURES_SETUP robot_init_files
  PASS_REGULAR_EXPRESSION
  "4 legs.*leg FL .* foot FL_foot: sphere 26\\.5 mm .* from its sphere.*guessed: nothing.*wrote .*trot_push\\.toml")
add_test(NAME cli.robot_init_sim
  COMMAND dwmpc sim --scenario ${init_dir}/trot_push.toml --duration 1.5 --out ${init_dir}/sim)
set_tests_properties(cli.robot_init_sim PROPERTIES FIXTURES_REQUIRED robot_init_files PASS_REGULAR_EXPRESSION
  "split_front_back\\.toml \\(2 subsystems\\).*did not fall.*health         healthy")
add_test(NAME cli.robot_init_no_overwrite
  COMMAND dwmpc robot init ${PROJECT_SOURCE_DIR}/configs/robots/quadruped.urdf --out ${init_dir})
set_tests_properties(cli.robot_init_no_overwrite PROPERTIES FIXTURES_REQUIRED robot_init_files PASS_REGULAR_EXPRESSION
  "exists \\(nothing written\\); --force overwrites")

# The public humanoid (../shared/reference: Talos with box feet) the same way: its box feet
# become flat soles of four corner contacts, and it walks on the written files with one
# subsystem per leg and one for the torso, head and arms (1.5 s: the ramp to 0.2 m/s and the
# first steps).
set(talos_dir ${CMAKE_CURRENT_BINARY_DIR}/robot_init_talos)
set(talos_ref ${PROJECT_SOURCE_DIR}/../shared/reference/robots)
add_test(NAME cli.robot_init_talos_prepare COMMAND ${CMAKE_COMMAND} -E rm -rf ${talos_dir})
set_tests_properties(cli.robot_init_talos_prepare PROPERTIES FIXTURES_SETUP robot_init_talos_clean)
add_test(NAME cli.robot_init_talos
  COMMAND dwmpc robot init ${talos_ref}/talos_reduced_box.urdf --srdf ${talos_ref}/talos.srdf --out ${talos_dir})
set_tests_properties(cli.robot_init_talos PROPERTIES FIXTURES_REQUIRED robot_init_talos_clean
  FIXTURES_SETUP robot_init_talos_files PASS_REGULAR_EXPRESSION
  "2 legs.*foot left_sole_link: flat sole 0\\.210 x 0\\.130 m.*limb torso_1_link +20 joints.*guessed.*wrote .*walk_push\\.toml")
add_test(NAME cli.robot_init_talos_walks
  COMMAND dwmpc sim --scenario ${talos_dir}/walk_push.toml --duration 1.5 --out ${talos_dir}/sim)
set_tests_properties(cli.robot_init_talos_walks PROPERTIES FIXTURES_REQUIRED robot_init_talos_files
  PASS_REGULAR_EXPRESSION "split_per_limb\\.toml \\(3 subsystems\\).*did not fall.*health         healthy.*\\(0 with a failed subsystem\\)")

# The closed loop over MPI, processes on this machine (mpirun --oversubscribe: more processes
# than its cores). The Python of Debian runs the script (the PATH's may be another).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(case identical prices rank_dies misuse)
  add_test(NAME mpi.closed_loop_${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_closed_loop.py ${case} $<TARGET_FILE:dwmpc>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_${case})
  # OpenMPI refuses root unless told (the script says so); leak checking leaves OpenMPI's own
  # allocations out (tests/data/lsan_openmpi.supp).
  # Alone: under a loaded ctest -j a process stopped by mpirun may be killed before it speaks.
  set_tests_properties(mpi.closed_loop_${case} PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/data/lsan_openmpi.supp:fast_unwind_on_malloc=0")
endforeach()
# A suite in shards (--shard I/N and --merge, and --shard mpi) gives the one-process suite.
add_test(NAME cli.suite_shards
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/suite_shards.py $<TARGET_FILE:dwmpc> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/suite_shards)
set_tests_properties(cli.suite_shards PROPERTIES TIMEOUT 900
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/data/lsan_openmpi.supp:fast_unwind_on_malloc=0")
