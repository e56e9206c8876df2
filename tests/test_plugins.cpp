// Loading backends at run time: the shipped sqp plugin, and each way loading can fail.
#include <gtest/gtest.h>

#include <dwmpc/ocp/gait.hpp>
#include <dwmpc/plugin.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <sqp_solver.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

const std::string kTestPlugins = DWMPC_TEST_PLUGIN_DIR;

}  // namespace

TEST(Plugins, ShippedSqpLoadsByNameAndSolves) {
  SolverRegistry registry;
  bool found = false;
  for (const auto& b : registry.available()) found |= b.name == "sqp";
  ASSERT_TRUE(found);
  SolverHandle solver = registry.create("sqp");
  EXPECT_EQ(solver->name(), "sqp");
  test::Stand s;
  solver->setup(*s.ocp);
  OcpTrajectory w = s.ocp->constantTrajectory(s.q, VecX::Zero(s.model.nv));
  EXPECT_EQ(solver->solve(w), SolverStatus::Converged);
  EXPECT_LE(solver->statistics().violation, 1e-6);
}

TEST(Plugins, EveryCallReachesThePlugin) {
  // The registry wraps a plugin's solver; a call the wrapper does not forward runs the
  // interface's default instead (shiftWarmStart would forget the warm start at every tick
  // of a receding horizon, resolveStep would take a new step). The plugin and the same
  // backend linked in must therefore give the same iterates through every call.
  SolverHandle plugin = SolverRegistry().create("sqp");
  sqp::SqpSolver linked;
  test::Stand a, b;
  const SolverOptions options = {{"mu_rti", 1e-2}};
  plugin->setOptions(options);
  linked.setOptions(options);
  plugin->setup(*a.ocp);
  linked.setup(*b.ocp);
  OcpTrajectory wa = a.ocp->constantTrajectory(a.q, VecX::Zero(a.model.nv));
  wa.q[3][2] += 0.02;  // off the stand: every step moves
  OcpTrajectory wb = wa;
  auto same = [&](const char* after) {
    for (int k = 0; k <= a.ocp->horizon(); ++k) {
      ASSERT_EQ(wa.q[k], wb.q[k]) << after << ", node " << k;
      ASSERT_EQ(wa.v[k], wb.v[k]) << after << ", node " << k;
    }
  };
  ASSERT_EQ(plugin->rtiStep(wa), SolverStatus::StepTaken);
  ASSERT_EQ(linked.rtiStep(wb), SolverStatus::StepTaken);
  same("rtiStep");
  const std::vector<VecX> change = test::gradientChange(*a.ocp, 1.0);  // a re-solve that moves the step
  ASSERT_EQ(plugin->resolveStep(wa, change), SolverStatus::StepTaken);
  ASSERT_EQ(linked.resolveStep(wb, change), SolverStatus::StepTaken);
  same("resolveStep");
  plugin->shiftWarmStart(1);
  linked.shiftWarmStart(1);
  ASSERT_EQ(plugin->rtiStep(wa), SolverStatus::StepTaken);
  ASSERT_EQ(linked.rtiStep(wb), SolverStatus::StepTaken);
  same("shiftWarmStart and rtiStep");
  std::vector<VecX> nu_plugin, nu_linked;
  ASSERT_TRUE(plugin->dynamicsMultipliers(nu_plugin));
  ASSERT_TRUE(linked.dynamicsMultipliers(nu_linked));
  ASSERT_EQ(nu_plugin.size(), static_cast<std::size_t>(a.ocp->horizon()));
  for (int k = 0; k < a.ocp->horizon(); ++k)
    ASSERT_EQ(nu_plugin[k], nu_linked[k]) << "multipliers, node " << k;
  EXPECT_GT(nu_plugin[1].cwiseAbs().maxCoeff(), 0.0);
  // ... and a forgotten warm start is a different step: the comparison can fail.
  OcpTrajectory wc = wb;
  linked.rtiStep(wb);
  plugin->resetWarmStart();
  plugin->rtiStep(wc);
  double differs = 0.0;
  for (int k = 0; k <= a.ocp->horizon(); ++k) differs = std::max(differs, (wb.v[k] - wc.v[k]).norm());
  EXPECT_GT(differs, 1e-9);
  // The diagnostic sink reaches the plugin's solver.
  std::vector<std::string> lines;
  plugin->setOptions({{"print_level", 1L}});
  plugin->setDiagnosticSink([&](const std::string& line) { lines.push_back(line); });
  plugin->rtiStep(wc);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("sqp   0", 0), 0u) << lines[0];
}

TEST(Plugins, UnknownBackendListsWhatWasFoundAndWhere) {
  SolverRegistry registry;
  registry.addSearchPath("/nowhere/plugins");
  const std::string msg = test::messageOf<std::exception>([&] { registry.create("ipopt_typo"); });
  EXPECT_NE(msg.find("unknown backend 'ipopt_typo'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sqp"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/nowhere/plugins"), std::string::npos) << msg;
}

TEST(Plugins, MissingFile) {
  const std::string msg =
      test::messageOf<std::exception>([] { SolverRegistry().load("/no/such/libdwmpc_backend_x.so"); });
  EXPECT_NE(msg.find("/no/such/libdwmpc_backend_x.so: plugin file not found"), std::string::npos) << msg;
}

TEST(Plugins, NotAPluginHasAMissingSymbol) {
  const std::string path = kTestPlugins + "/libnot_a_plugin.so";
  const std::string msg = test::messageOf<std::exception>([&] { SolverRegistry().load(path); });
  EXPECT_NE(msg.find(path + ": not a dwmpc backend plugin: missing symbol dwmpc_plugin_abi_version"),
            std::string::npos)
      << msg;
}

TEST(Plugins, AbiMismatchIsRefused) {
  const std::string path = kTestPlugins + "/libdwmpc_backend_bad_abi.so";
  const std::string msg = test::messageOf<std::exception>([&] { SolverRegistry().load(path); });
  // bad_abi.cpp reports the SDK's version + 41.
  const std::string expected = path + ": plugin ABI version " +
                               std::to_string(DWMPC_PLUGIN_ABI_VERSION + 41) + ", this dwmpc expects " +
                               std::to_string(DWMPC_PLUGIN_ABI_VERSION);
  EXPECT_NE(msg.find(expected), std::string::npos) << msg;
}

TEST(Plugins, ThrowingSetupNamesTheFileAndSolveBecomesAStatus) {
  const std::string path = kTestPlugins + "/libdwmpc_backend_throwing.so";
  SolverRegistry registry;
  registry.addSearchPath(kTestPlugins);
  SolverHandle solver = registry.create("throwing");
  test::Stand s;
  const std::string msg = test::messageOf<std::exception>([&] { solver->setup(*s.ocp); });
  EXPECT_NE(msg.find(path + ": setup failed: this backend always fails in setup"), std::string::npos) << msg;
  OcpTrajectory w = s.ocp->constantTrajectory(s.q, VecX::Zero(s.model.nv));
  EXPECT_EQ(solver->solve(w), SolverStatus::NumericalError);
}

TEST(Plugins, SearchPathOrder) {
  SolverRegistry registry;
  registry.addSearchPath("/first");
  ::setenv("DWMPC_PLUGIN_PATH", "/second:/third", 1);
  const auto path = registry.searchPath();
  ::unsetenv("DWMPC_PLUGIN_PATH");
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[0], "/first");
  EXPECT_EQ(path[1], "/second");
  EXPECT_EQ(path[2], "/third");
}

TEST(Plugins, BadSqpOptionsNameTheKey) {
  SolverHandle solver = SolverRegistry().create("sqp");
  std::string msg = test::messageOf<std::exception>([&] { solver->setOptions({{"max_iteration", 10L}}); });
  EXPECT_NE(msg.find("unknown option 'max_iteration'"), std::string::npos) << msg;
  msg = test::messageOf<std::exception>([&] {
    solver->setOptions({{"max_iterations", std::string("ten")}});
  });
  EXPECT_NE(msg.find("'max_iterations': expected an integer"), std::string::npos) << msg;
  msg = test::messageOf<std::exception>([&] { solver->setOptions({{"tolerance_violation", -1.0}}); });
  EXPECT_NE(msg.find("'tolerance_violation': expected a positive number"), std::string::npos) << msg;
}
