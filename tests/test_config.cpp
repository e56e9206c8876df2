// Problem and suite files: every mistake is an error naming the file and the key.
#include <gtest/gtest.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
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

}  // namespace

TEST(Config, ShippedProblemsLoad) {
  for (const char* p : {"quadruped_stand", "quadruped_trot", "quadruped_trot_mpc", "quadruped_arm_trot",
                        "quadruped_arm_trot_mpc", "quadruped_arm_spiral"}) {
    const ProblemConfig c = loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + p + ".toml");
    EXPECT_NO_THROW(buildProblem(c)) << p;
  }
  const ProblemConfig trot =
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_trot.toml");
  EXPECT_EQ(trot.dt.size(), 50u);
  EXPECT_DOUBLE_EQ(trot.command.base_velocity.x(), 0.3);
  EXPECT_EQ(std::get<long>(trot.solver_options.at("max_iterations")), 100);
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
      {"ee_no_frame.toml", base + "\n[end_effector]\nsize = 0.1\n", "end_effector.frame: missing"},
      {"ee_bad_frame.toml", base + "\n[end_effector]\nframe = \"FL_fot\"\n",
       "end_effector.frame: no frame 'FL_fot'"},
      {"ee_bad_path.toml", base + "\n[end_effector]\nframe = \"FL_foot\"\npath = \"circle\"\n",
       "end_effector.path: expected \"triangular_spiral\""},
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
