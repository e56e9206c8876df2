// Split definitions: the shipped splits resolve, and every mistake names the file, the
// subsystem and the name.
#include <gtest/gtest.h>

#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <dwmpc/subsystems/split_config.hpp>
#include <filesystem>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

const std::vector<std::string> kFeet = {"FL_foot", "FR_foot", "RL_foot", "RR_foot"};

std::string splitPath(const std::string& name) {
  return std::string(DWMPC_CONFIG_DIR) + "/splits/" + name + ".toml";
}

std::string errorOf(const std::string& text, const RobotModel& model) {
  const std::string path = test::writeTemp("split_case.toml", text);
  try {
    SplitConfig s = loadSplitConfig(path);
    resolveSplit(s, model, kFeet);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

}  // namespace

TEST(SplitConfig, ShippedSplitsResolve) {
  const RobotModel quad = loadUrdf(test::robotPath("quadruped"));
  const RobotModel arm = loadUrdf(test::robotPath("quadruped_arm"));
  SplitConfig fb = loadSplitConfig(splitPath("quadruped_front_back"));
  resolveSplit(fb, quad, kFeet);
  ASSERT_EQ(fb.subsystems.size(), 2u);
  EXPECT_EQ(fb.subsystems[0].name, "front");
  EXPECT_EQ(fb.subsystems[0].joint_indices, quad.jointsWithPrefix({"FL_", "FR_"}));
  EXPECT_EQ(fb.subsystems[1].contact_indices, (std::vector<int>{2, 3}));
  SplitConfig three = loadSplitConfig(splitPath("quadruped_arm_three"));
  resolveSplit(three, arm, kFeet);
  ASSERT_EQ(three.subsystems.size(), 3u);
  EXPECT_EQ(three.subsystems[0].name, "arm");
  EXPECT_EQ(three.subsystems[0].joint_indices.size(), 6u);
  EXPECT_TRUE(three.subsystems[0].contact_indices.empty());
  for (const RobotModel* m : {&quad, &arm}) {
    SplitConfig c = loadSplitConfig(splitPath("centralized"));
    resolveSplit(c, *m, kFeet);
    ASSERT_EQ(c.subsystems.size(), 1u);
    EXPECT_EQ(static_cast<int>(c.subsystems[0].joint_indices.size()), m->nj);
    EXPECT_EQ(c.subsystems[0].contact_indices, (std::vector<int>{0, 1, 2, 3}));
  }
  // contacts = "all" takes the problem's contacts, whichever robot's they are.
  SplitConfig biped = loadSplitConfig(splitPath("centralized"));
  resolveSplit(biped, quad, {"RL_foot", "RR_foot"});
  EXPECT_EQ(biped.subsystems[0].contacts, (std::vector<std::string>{"RL_foot", "RR_foot"}));
  EXPECT_EQ(biped.subsystems[0].contact_indices, (std::vector<int>{0, 1}));
}

TEST(SplitConfig, MistakesAreNamed) {
  const RobotModel quad = loadUrdf(test::robotPath("quadruped"));
  const std::string hind =
      "[subsystems.hind]\njoint_prefixes = [\"RL_\", \"RR_\"]\ncontacts = [\"RL_foot\", \"RR_foot\"]\n";
  // A joint left out.
  std::string msg = errorOf(
      "[subsystems.front]\njoint_prefixes = [\"FL_\"]\ncontacts = [\"FL_foot\", \"FR_foot\"]\n" + hind, quad);
  EXPECT_NE(msg.find("joint 'FR_hip_joint' is in no subsystem"), std::string::npos) << msg;
  EXPECT_NE(msg.find("split_case.toml"), std::string::npos) << msg;
  // A joint twice.
  msg = errorOf(
      "[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\", \"RL_\"]\ncontacts = [\"FL_foot\", "
      "\"FR_foot\"]\n" +
          hind,
      quad);
  EXPECT_NE(msg.find("'RL_hip_joint' is already in subsystem"), std::string::npos) << msg;
  // An unknown joint, with a suggestion.
  msg = errorOf("[subsystems.front]\njoints = [\"FL_hip_jont\"]\njoint_prefixes = [\"FR_\"]\n" + hind, quad);
  EXPECT_NE(msg.find("subsystems.front.joints: no moving joint 'FL_hip_jont'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'FL_hip_joint'"), std::string::npos) << msg;
  // contacts neither a list nor "all".
  msg = errorOf("[subsystems.all]\njoint_prefixes = [\"\"]\ncontacts = \"every\"\n", quad);
  EXPECT_NE(msg.find("subsystems.all.contacts: expected a list of contact frames or \"all\""),
            std::string::npos)
      << msg;
  // An unknown contact, a prefix that matches nothing, an unknown key.
  msg = errorOf("[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\ncontacts = [\"FL_fot\"]\n" + hind,
                quad);
  EXPECT_NE(msg.find("subsystems.front.contacts: 'FL_fot' is not a contact frame"), std::string::npos) << msg;
  msg = errorOf("[subsystems.front]\njoint_prefixes = [\"XX_\"]\n" + hind, quad);
  EXPECT_NE(msg.find("subsystems.front.joint_prefixes: no joint starts with 'XX_'"), std::string::npos)
      << msg;
  msg = errorOf("[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\n" + hind +
                    "[consensus]\nlocal = \"newton\"\n",
                quad);
  EXPECT_NE(msg.find("consensus.local: expected \"newton_step\""), std::string::npos) << msg;
  msg = errorOf(
      "[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\n" + hind + "[consensus]\nrho = -1\n", quad);
  EXPECT_NE(msg.find("consensus.rho"), std::string::npos) << msg;
  msg = errorOf(
      "[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\n" + hind + "[consensus]\nthreads = -1\n",
      quad);
  EXPECT_NE(msg.find("consensus.threads"), std::string::npos) << msg;
  msg = errorOf("[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\n" + hind +
                    "[consensus]\ninner_iterations = 0\n",
                quad);
  EXPECT_NE(msg.find("consensus.inner_iterations"), std::string::npos) << msg;
  msg = errorOf("[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\n" + hind +
                    "[consensus]\nsensitivity_relaxation = 0.0\n",
                quad);
  EXPECT_NE(msg.find("consensus.sensitivity_relaxation"), std::string::npos) << msg;
  msg = errorOf("[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\n" + hind +
                    "[consensus]\nshifted_dual_scale = 1.5\n",
                quad);
  EXPECT_NE(msg.find("consensus.shifted_dual_scale"), std::string::npos) << msg;
  msg = errorOf("[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\n" + hind +
                    "[consensus]\nexchange_sensitivities = 1\n",
                quad);
  EXPECT_NE(msg.find("consensus.exchange_sensitivities"), std::string::npos) << msg;
  msg = errorOf("[subsystems.front]\njoint_prefix = [\"FL_\"]\n" + hind, quad);
  EXPECT_NE(msg.find("subsystems.front.joint_prefix: unknown key"), std::string::npos) << msg;
  // A subsystem that owns nothing, and backend options the backends would misread.
  msg = errorOf(
      "[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\ncontacts = [\"FL_foot\", \"FR_foot\"]\n" +
          hind + "[subsystems.idle]\nbackend = \"sqp\"\n",
      quad);
  EXPECT_NE(msg.find("subsystems.idle: no joints and no contacts"), std::string::npos) << msg;
  msg = errorOf(
      "[subsystems.front]\njoint_prefixes = [\"FL_\", \"FR_\"]\nbackend = \"ipopt\"\n"
      "[subsystems.front.options]\ntolerance = nan\n" +
          hind,
      quad);
  EXPECT_NE(msg.find("subsystems.front.options.tolerance: expected a finite number"), std::string::npos)
      << msg;
}

// A scenario's [consensus] table is read with the scenario (not again when applied: the
// file may be gone) and sets only the keys it gives over the split's settings.
TEST(SplitConfig, ScenarioConsensusOverridesOnlyWhatItGives) {
  const std::string split_path = test::writeTemp("override_split.toml",
                                                 "[subsystems.all]\ncontacts = \"all\"\njoint_prefixes = [\"\"]\n"
                                                 "[consensus]\nrho_linear = 100.0\nrho_angular = 50.0\n"
                                                 "max_iterations = 7\n");
  const std::string scenario_path = test::writeTemp(
      "override_scenario.toml", "[scenario]\nproblem = \"" + std::string(DWMPC_CONFIG_DIR) +
                                    "/problems/quadruped_trot_mpc.toml\"\nsplit = \"" + split_path +
                                    "\"\nmjcf = \"" + std::string(DWMPC_CONFIG_DIR) +
                                    "/robots/quadruped.xml\"\n[consensus]\nrho_linear = 1000.0\n"
                                    "inner_iterations = 3\nlocal = \"solve\"\n");
  const ScenarioConfig scenario = loadScenarioConfig(scenario_path);
  std::filesystem::remove(scenario_path);
  SplitConfig split = loadSplitConfig(split_path);
  ASSERT_EQ(split.consensus.rho_angular, 50.0);
  scenario.consensus.applyTo(split.consensus);
  EXPECT_EQ(split.consensus.rho_linear, 1000.0);
  EXPECT_EQ(split.consensus.rho_angular, 50.0) << "not given by the scenario: the split's";
  EXPECT_EQ(split.consensus.max_iterations, 7);
  EXPECT_EQ(split.consensus.inner_iterations, 3);
  EXPECT_TRUE(split.consensus.local_solve);
  EXPECT_EQ(split.consensus.sigma, ConsensusSettings().sigma);
  // "rho" sets both entries unless one is given apart.
  const std::string both = test::writeTemp("override_both.toml",
                                           "[subsystems.all]\ncontacts = \"all\"\njoint_prefixes = [\"\"]\n"
                                           "[consensus]\nrho = 20.0\nrho_angular = 5.0\n");
  const SplitConfig s2 = loadSplitConfig(both);
  EXPECT_EQ(s2.consensus.rho_linear, 20.0);
  EXPECT_EQ(s2.consensus.rho_angular, 5.0);
}
