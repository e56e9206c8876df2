// Problem and suite files: every mistake is an error naming the file and the key.
#include <gtest/gtest.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <fstream>
#include <sstream>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

std::string shippedStand() {
  std::ifstream in(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_stand.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  // Make the robot path absolute so that the copy can live in the temp directory.
  const std::string rel = "\"../robots/quadruped.urdf\"";
  text.replace(text.find(rel), rel.size(), "\"" + std::string(DWMPC_CONFIG_DIR) + "/robots/quadruped.urdf\"");
  return text;
}

std::string errorFor(const std::string& name, const std::string& text) {
  const std::string path = test::writeTemp(name, text);
  try {
    buildProblem(loadProblemConfig(path));
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted " << name;
  return "";
}

/// The problem text with its nominal_joints line replaced by `value`.
std::string withNominal(const std::string& text, const std::string& value) {
  const std::size_t begin = text.find("nominal_joints = ");
  const std::size_t end = text.find('\n', begin);
  return text.substr(0, begin) + "nominal_joints = " + value + text.substr(end);
}

}  // namespace

TEST(Config, ShippedProblemsLoad) {
  for (const char* p : {"quadruped_stand", "quadruped_trot", "quadruped_trot_mpc", "quadruped_arm_trot",
                        "quadruped_arm_trot_mpc", "quadruped_arm_spiral", "biped_stand_up_mpc"}) {
    const ProblemConfig c = loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + p + ".toml");
    EXPECT_NO_THROW(buildProblem(c)) << p;
  }
  const ProblemConfig trot =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_trot.toml");
  EXPECT_EQ(trot.dt.size(), 50u);
  EXPECT_DOUBLE_EQ(trot.command.base_velocity.x(), 0.3);
  EXPECT_EQ(std::get<long>(trot.solver_options.at("max_iterations")), 100);
}

TEST(Config, NominalJointsByNameOrPrefixEqualTheList) {
  const std::string base = shippedStand();
  const std::string named =
      withNominal(base,
                  "{ FL_hip_joint = 0.2, FR_hip_joint = -0.2, RL_hip_joint = 0.2, RR_hip_joint = -0.2, FL_ = "
                  "0.8, FR_ = 0.8, "
                  "RL_ = 0.8, RR_ = 0.8, FL_calf_joint = -1.8, FR_calf_joint = -1.8, RL_calf_joint = -1.8, "
                  "RR_calf_joint = -1.8 }");
  const BuiltProblem by_list = buildProblem(loadProblemConfig(test::writeTemp("list.toml", base)));
  const BuiltProblem by_name = buildProblem(loadProblemConfig(test::writeTemp("named.toml", named)));
  EXPECT_EQ(by_list.ocp->initialConfiguration(), by_name.ocp->initialConfiguration());
}

TEST(Config, TorqueAndVelocityLimitsOverTheUrdfsByJointOrPrefix) {
  const std::string text =
      shippedStand() + "\n[limits]\ntorque = { FL_ = 20.0, FL_calf_joint = 30.0 }\nvelocity = 12.0\n";
  const BuiltProblem b = buildProblem(loadProblemConfig(test::writeTemp("limits.toml", text)));
  const RobotModel& m = *b.model;
  EXPECT_EQ(m.bodies[m.jointIndex("FL_hip_joint") + 1].effort, 20.0);
  EXPECT_EQ(m.bodies[m.jointIndex("FL_calf_joint") + 1].effort, 30.0);
  EXPECT_EQ(m.bodies[m.jointIndex("FR_hip_joint") + 1].effort, 44.0);  // the URDF's
  for (int j = 0; j < m.nj; ++j) EXPECT_EQ(m.bodies[j + 1].velocity, 12.0);
}

TEST(Config, MistakesNameTheFileAndTheKey) {
  const std::string base = shippedStand();
  struct Case {
    const char* name;
    std::string text;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {"unknown_key.toml", base + "\n[limits]\nfriciton = 0.3\n", "limits.friciton: unknown key"},
      {"wrong_type.toml", base + "\n[limits]\nfriction = \"high\"\n", "limits.friction: expected a number"},
      {"out_of_range.toml", base + "\n[limits]\nfriction = -1.0\n",
       "limits.friction: -1.000000 is out of range"},
      {"bad_nodes.toml", std::string(base).replace(base.find("nodes = 10"), 10, "nodes = 0"),
       "horizon.nodes: 0 is out of range"},
      {"bad_joints.toml",
       std::string(base).replace(base.find("nominal_joints = ["), 18, "nominal_joints = [0.0, "),
       "robot.nominal_joints: expected 12 values"},
      {"bad_contact.toml", std::string(base).replace(base.find("\"FL_foot\""), 9, "\"FL_fot\""),
       "robot.contacts: no frame 'FL_fot'"},
      {"syntax.toml", base + "\n[gait\n", "syntax.toml:"},
      {"sole_no_contact.toml", base + "\n[robot.soles]\nFL_fot = { length = 0.1, width = 0.05 }\n",
       "robot.soles.FL_fot: 'FL_fot' is not one of robot.contacts (closest: 'FL_foot'"},
      {"sole_no_width.toml", base + "\n[robot.soles]\nFL_foot = { length = 0.1 }\n",
       "robot.soles.FL_foot.width: missing"},
      {"sole_flat_zero.toml", base + "\n[robot.soles]\nFL_foot = { length = 0.0, width = 0.05 }\n",
       "robot.soles.FL_foot.length: 0.000000 is out of range"},
      {"sole_not_table.toml", base + "\n[robot.soles]\nFL_foot = 0.1\n",
       "robot.soles.FL_foot: expected a table"},
      {"sole_key.toml",
       base + "\n[robot.soles]\nFL_foot = { length = 0.1, width = 0.05, center = [0, 0, 0] }\n",
       "robot.soles.FL_foot.center: unknown key"},
      {"ee_no_frame.toml", base + "\n[end_effector]\nsize = 0.1\n", "end_effector.frame: missing"},
      {"ee_bad_frame.toml", base + "\n[end_effector]\nframe = \"FL_fot\"\n",
       "end_effector.frame: no frame 'FL_fot'"},
      {"ee_bad_path.toml", base + "\n[end_effector]\nframe = \"FL_foot\"\npath = \"circle\"\n",
       "end_effector.path: expected \"triangular_spiral\""},
      {"up_bad_foot.toml", base + "\n[stand_up]\nlifted = [\"FL_fot\"]\n",
       "stand_up.lifted: 'FL_fot' is not one of robot.contacts (closest: 'FL_foot'"},
      {"up_all_feet.toml",
       base + "\n[stand_up]\nlifted = [\"FL_foot\", \"FR_foot\", \"RL_foot\", \"RR_foot\"]\n",
       "stand_up.lifted: at least one contact must stay on the ground"},
      {"up_no_feet.toml", base + "\n[stand_up]\npitch = 1.0\n", "stand_up.lifted: missing"},
      {"up_bad_joints.toml", base + "\n[stand_up]\nlifted = [\"FL_foot\"]\nupright_joints = [0.0]\n",
       "stand_up.upright_joints: expected 12 values"},
      {"up_walk_first.toml", base + "\n[stand_up]\nlifted = [\"FL_foot\"]\nstart = 1.0\nwalk_start = 0.5\n",
       "stand_up.walk_start: 0.500000 is out of range"},
      // Values the solver cannot use are refused here, naming the key.
      {"int_overflow.toml", base + "\n[solver.options]\nmax_iterations = 2147483648\n",
       "solver.options.max_iterations: 2147483648 is out of range (expected an integer in [-2147483648, "
       "2147483647])"},
      {"nan_option.toml", base + "\n[solver.options]\ntolerance_violation = nan\n",
       "solver.options.tolerance_violation: expected a finite number"},
      {"twice.toml", std::string(base).replace(base.find("\"RR_foot\""), 9, "\"FL_foot\""),
       "robot.contacts: 'FL_foot' is listed twice"},
      {"no_contacts.toml",
       std::string(base).replace(base.find("[\"FL_foot\", \"FR_foot\", \"RL_foot\", \"RR_foot\"]"), 44, "[]"),
       "robot.contacts: expected at least one contact frame"},
      {"outside_limits.toml", std::string(base).replace(base.find("-1.8, -0.2"), 4, "-3.0"),
       "robot.nominal_joints[2]: -3.000000 for joint 'FL_calf_joint' is outside its limits [-2.775"},
      {"nan_joint.toml", std::string(base).replace(base.find("0.2, 0.8"), 3, "nan"),
       "robot.nominal_joints[0]: nan is out of range"},
      {"ground_far.toml",
       std::string(base).replace(base.find("ground_height = 0.0265"), 22, "ground_height = 1e5"),
       "robot.ground_height: 100000.000000 is out of range [-100.000000, 100.000000]"},
      {"big_dt.toml", std::string(base).replace(base.find("dt = 0.01"), 9, "dt = 3.14"),
       "horizon.dt: 3.140000 is out of range"},
      {"inf_phase.toml",
       std::string(base).replace(base.find("duty_factor = 1.0"), 17,
                                 "duty_factor = 1.0\nphase_offsets = [0.0, -inf, 0.5, 0.0]"),
       "gait.phase_offsets[1]: -inf"},
      {"huge_velocity.toml", base + "\n[command]\nbase_velocity = [1e308, 0.0, 0.0]\n",
       "command.base_velocity[0]: "},
      {"hip_contact.toml", std::string(base).replace(base.find("\"FL_foot\""), 9, "\"FL_hip\""),
       "robot.contacts: 'FL_hip' is "},
      {"limit_unknown.toml", base + "\n[limits]\ntorque = { FL_knee = 20.0 }\n",
       "limits.torque.FL_knee: no joint of "},
      {"limit_negative.toml", base + "\n[limits]\nvelocity = -1.0\n",
       "limits.velocity: -1.000000 is out of range"},
      // The posture by joint name or prefix: every key a joint, every joint a value, within limits.
      {"named_unknown.toml", withNominal(base, "{ FL_hip_jiont = 0.2 }"),
       "robot.nominal_joints.FL_hip_jiont: no joint of "},
      {"named_missing.toml", withNominal(base, "{ FL_ = 0.0, FL_calf_joint = -1.8 }"),
       "robot.nominal_joints: no value for joint(s) FR_hip_joint, FR_thigh_joint"},
      {"named_limits.toml",
       withNominal(base,
                   "{ FL_hip_joint = 0.2, FL_thigh_joint = 0.8, FL_calf_joint = -3.0, FR_ = 0.5, RL_ = 0.5, "
                   "RR_ = 0.5 }"),
       "robot.nominal_joints.FL_calf_joint: -3.000000 for joint 'FL_calf_joint' is outside its limits"},
  };
  for (const auto& c : cases) {
    const std::string msg = errorFor(c.name, c.text);
    EXPECT_NE(msg.find(c.name), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.name << ": " << msg;
  }
}

TEST(Config, SuiteMistakes) {
  const std::string path = test::writeTemp(
      "suite_bad.toml", "[suite]\nname = \"x\"\n[[case]]\nproblem = \"p.toml\"\nbackend = [\"sqp\"]\n");
  try {
    loadSuiteConfig(path);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("suite_bad.toml: case[0].backend: unknown key"), std::string::npos)
        << e.what();
  }
  const SuiteConfig smoke = loadSuiteConfig(std::string(DWMPC_CONFIG_DIR) + "/suites/smoke.toml");
  ASSERT_EQ(smoke.cases.size(), 1u);
  EXPECT_EQ(smoke.cases[0].backends.size(), 3u);
  EXPECT_EQ(smoke.cases[0].nodes, 4);
}

TEST(Config, VelocityRampRisesLinearlyAndThePositionFollowsItsIntegral) {
  ProblemConfig c = loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_trot_mpc.toml");
  c.command.ramp_time = 0.4;
  const BuiltProblem b = buildProblem(c);
  const VecX q0 = b.ocp->initialConfiguration();
  const std::vector<double> dt(60, 0.01);
  // From t = 0.1 s: 0.3 m/s x t / 0.4 until 0.4 s, then 0.3 m/s.
  const ReferenceStart start = referenceStartAt(*b.model, b.contacts, q0, 0.1);
  const auto refs = gaitReferences(c.gait, b.command, start, q0.tail(b.model->nj), dt);
  for (int k : {0, 10, 29, 30, 45, 60}) {
    const double t = 0.1 + 0.01 * k;
    EXPECT_NEAR(refs[k].base_linear_velocity.x(), 0.3 * std::min(1.0, t / 0.4), 1e-12) << k;
    // The distance from the start: the ramp's integral from 0.1 s.
    auto F = [](double s) { return s < 0.4 ? 0.5 * s * s / 0.4 : s - 0.2; };
    EXPECT_NEAR(refs[k].base_position.x() - q0[0], 0.3 * (F(t) - F(0.1)), 1e-12) << k;
  }
  // Without a ramp: the full velocity from the first node.
  c.command.ramp_time = 0.0;
  const BuiltProblem flat = buildProblem(c);
  const auto refs0 = gaitReferences(c.gait, flat.command, start, q0.tail(b.model->nj), dt);
  EXPECT_NEAR(refs0[0].base_linear_velocity.x(), 0.3, 1e-12);
  EXPECT_NEAR(refs0[60].base_position.x() - q0[0], 0.3 * 0.6, 1e-12);
}

TEST(Config, EndEffectorPathFollowsTheCommandAndStartsAtTheStandingPose) {
  const ProblemConfig c =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_arm_spiral.toml");
  // Without a pitch the spiral advances with the commanded velocity: the robot keeps up.
  EXPECT_DOUBLE_EQ(c.end_effector_path.pitch, 0.3 * c.end_effector_path.period);
  const BuiltProblem b = buildProblem(c);
  ASSERT_GE(b.end_effector, 0);
  EXPECT_EQ(b.ocp->endEffector(), b.end_effector);
  const auto& refs = b.ocp->references();
  ASSERT_TRUE(refs.front().track_end_effector);
  EXPECT_LT((refs.front().end_effector_position - b.end_effector_origin).norm(), 1e-12);
  const double t_end = 0.01 * (refs.size() - 1);
  EXPECT_LT(
      (refs.back().end_effector_position - (b.end_effector_origin + b.end_effector_path.at(t_end))).norm(),
      1e-12);
}

TEST(Config, StandUpReferencesPitchLiftAndWalk) {
  // The shipped stand-up: standing on four feet, then at 0.5 s the pitch reference steps
  // nose-up, the front feet are lifted for good (no force, no swing target) and the base
  // reference rises; the hind feet stand until the walk starts, then alternate; heading
  // stays defined.
  const ProblemConfig c =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/biped_stand_up_mpc.toml");
  const BuiltProblem b = buildProblem(c);
  const StandUpSettings& su = c.gait.stand_up;
  ASSERT_TRUE(su.enabled);
  ASSERT_EQ(su.lifted, (std::vector<int>{0, 1}));
  const VecX q0 = b.ocp->initialConfiguration();
  ReferenceStart start = referenceStartAt(*b.model, b.contacts, q0, 0.0);
  const int walk = static_cast<int>(std::lround(su.walk_start / 0.01));  // the walk's first node
  const std::vector<double> dt(walk + 100, 0.01);                        // references until 1 s into the walk
  const auto refs = gaitReferences(c.gait, b.command, start, q0.tail(b.model->nj), dt);
  auto pitchOf = [](const Quat& q) { return noseUpPitch(q.toRotationMatrix()); };
  // Node 0 (t = 0): standing, level, at the standing height, no velocity.
  EXPECT_NEAR(pitchOf(refs[0].base_orientation), 0.0, 1e-12);
  for (int f = 0; f < 4; ++f) EXPECT_TRUE(refs[0].stance[f]) << f;
  EXPECT_NEAR(refs[0].base_position.z(), q0[2], 1e-12);
  EXPECT_EQ(refs[0].base_linear_velocity.norm(), 0.0);
  // Node 100 (t = 1 s, the ramp's end): upright reference, front feet lifted, hind feet
  // standing still.
  const NodeReference& up = refs[100];
  EXPECT_NEAR(pitchOf(up.base_orientation), su.pitch, 1e-6);
  EXPECT_TRUE(up.lifted[0] && up.lifted[1]);
  EXPECT_FALSE(up.stance[0] || up.stance[1]);
  EXPECT_TRUE(up.stance[2] && up.stance[3]);
  EXPECT_FALSE(up.lifted[2] || up.lifted[3]);
  EXPECT_NEAR(up.base_position.z(), su.upright_base_height, 1e-12);
  EXPECT_NEAR(up.base_position.x(), q0[0], 1e-12);  // no motion before the walk
  EXPECT_EQ(up.joint_positions, su.upright_joints);
  // The hind feet's footholds move under the hips' pitched position (x -> x cos p).
  EXPECT_NEAR(up.foot_positions[2].x() - up.base_position.x(), start.nominal_feet[2].x() * std::cos(su.pitch),
              1e-9);
  // After the walk starts the hind feet alternate, and the command applies.
  int both_swing = 0, hind_swing[2] = {0, 0};
  for (int k = walk + 1; k <= walk + 100; ++k) {
    EXPECT_TRUE(refs[k].lifted[0] && refs[k].lifted[1]);
    both_swing += !refs[k].stance[2] && !refs[k].stance[3];
    hind_swing[0] += !refs[k].stance[2];
    hind_swing[1] += !refs[k].stance[3];
    EXPECT_NEAR(refs[k].base_linear_velocity.x(), 0.2, 1e-12);
  }
  EXPECT_EQ(both_swing, 0);
  // Each hind foot swings (1 - duty factor) of the second after the walk's start.
  const double swing_nodes = (1.0 - su.walk_duty_factor) * 100;
  EXPECT_GT(swing_nodes, 5.0);
  EXPECT_NEAR(hind_swing[0], swing_nodes, 2.0);
  EXPECT_NEAR(hind_swing[1], swing_nodes, 2.0);
  EXPECT_GT(refs[walk + 100].base_position.x() - refs[walk].base_position.x(), 0.19);
  // Heading of an upright base: defined, and the yaw it was built with.
  for (double yaw : {0.0, 0.7, -2.5}) {
    const Mat3 R =
        (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(-1.5, Vec3::UnitY())).toRotationMatrix();
    EXPECT_NEAR(headingOf(R), yaw, 1e-9) << yaw;
    EXPECT_NEAR(noseUpPitch(R), 1.5, 1e-9);
    const Mat3 level = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    EXPECT_NEAR(headingOf(level), yaw, 1e-9);
  }
}

// Paths that are no configuration file are refused before they are read, naming the key.
TEST(Config, DirectoriesAndDevicesAreRefusedBeforeReading) {
  std::string msg;
  try {
    loadProblemConfig(DWMPC_CONFIG_DIR);
  } catch (const ConfigError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find(": is a directory (expected a TOML file)"), std::string::npos) << msg;
  const std::string scenario = test::writeTemp(
      "device_scenario.toml", std::string("[scenario]\nproblem = \"") + DWMPC_CONFIG_DIR +
                                  "/problems/quadruped_trot_mpc.toml\"\nsplit = \"" + DWMPC_CONFIG_DIR +
                                  "/splits/centralized.toml\"\nmjcf = \"/dev/zero\"\n");
  msg.clear();
  try {
    loadScenarioConfig(scenario);
  } catch (const ConfigError& e) {
    msg = e.what();
  }
  EXPECT_NE(
      msg.find(
          "device_scenario.toml: scenario.mjcf: /dev/zero: not a regular file (expected a MuJoCo XML file)"),
      std::string::npos)
      << msg;
}

// A sole is four corner contacts; offsets and lifted feet name the foot and hold for its corners.
TEST(Config, SolesExpandToFourCornerContactsFootAfterFoot) {
  std::string text = shippedStand();
  text += "\n[robot.soles]\nFR_foot = { length = 0.02, width = 0.01, centre = [0.005, 0.0, 0.0] }\n";
  const std::size_t gait = text.find("[gait]");
  ASSERT_NE(gait, std::string::npos);
  text.insert(text.find('\n', gait) + 1, "phase_offsets = [0.0, 0.5, 0.25, 0.75]\n");
  const ProblemConfig c = loadProblemConfig(test::writeTemp("soles.toml", text));
  EXPECT_EQ(c.feet, (std::vector<std::string>{"FL_foot", "FR_foot", "RL_foot", "RR_foot"}));
  EXPECT_EQ(c.contacts,
            (std::vector<std::string>{"FL_foot", "FR_foot:front_left", "FR_foot:front_right",
                                      "FR_foot:back_left", "FR_foot:back_right", "RL_foot", "RR_foot"}));
  EXPECT_EQ(c.contact_foot, (std::vector<int>{0, 1, 1, 1, 1, 2, 3}));
  EXPECT_EQ(c.gait.phase_offsets, (std::vector<double>{0.0, 0.5, 0.5, 0.5, 0.5, 0.25, 0.75}));
  // The corners sit on the foot's body at the sole's rectangle around its centre (a small
  // sole: the quadruped's foot frame tilts with its calf, and a corner must reach the ground).
  const BuiltProblem b = buildProblem(c);
  const RobotModel& m = *b.model;
  const Frame& foot = m.frames[static_cast<std::size_t>(m.frameId("FR_foot"))];
  const Frame& corner = m.frames[static_cast<std::size_t>(m.frameId("FR_foot:back_right"))];
  EXPECT_EQ(corner.body, foot.body);
  EXPECT_TRUE(corner.placement.p.isApprox(foot.placement.act(Vec3(0.005 - 0.01, -0.005, 0.0)), 1e-15));
  EXPECT_EQ(b.contacts.size(), 7u);
}
