// The three shipped backends on one short problem: each converges, and they agree on the
// optimum (the smoke comparison of the solver suite, small enough for ctest).
#include <gtest/gtest.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/solver_registry.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

TEST(Backends, AllThreeConvergeAndAgreeOnAShortStand) {
  ProblemConfig config = loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_stand.toml");
  config.dt.assign(4, 0.01);  // N = 4: SLSQP is dense
  SolverRegistry registry;
  std::vector<double> costs;
  for (const char* name : {"sqp", "ipopt", "nlopt"}) {
    BuiltProblem b = buildProblem(config);
    SolverHandle solver = registry.create(name);
    solver->setup(*b.ocp);
    OcpTrajectory w = b.initial_guess;
    const SolverStatus status = solver->solve(w);
    EXPECT_EQ(status, SolverStatus::Converged) << name << ": " << toString(status);
    EXPECT_LE(solver->statistics().violation, 1e-6) << name;
    costs.push_back(solver->statistics().cost);
    std::printf("%-6s cost %.10e  violation %.2e  %.3f s\n", name, solver->statistics().cost,
                solver->statistics().violation, solver->statistics().total_seconds);
  }
  for (double c : costs) EXPECT_LT(std::abs(c - costs[0]) / std::abs(costs[0]), 1e-4);
}

// The dynamics multipliers that the consensus engine prices the subsystems' coupling with:
// sqp and Ipopt solve the same problem and must report the same ones (with the Lagrangian
// f + nu^T defect both); NLopt's SLSQP reports none.
TEST(Backends, SqpAndIpoptReportTheSameDynamicsMultipliers) {
  ProblemConfig config = loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_stand.toml");
  config.dt.assign(6, 0.01);
  SolverRegistry registry;
  std::vector<std::vector<VecX>> nu(2);
  const char* names[] = {"sqp", "ipopt"};
  for (int i = 0; i < 2; ++i) {
    BuiltProblem b = buildProblem(config);
    SolverHandle solver = registry.create(names[i]);
    solver->setOptions(i == 0 ? SolverOptions{{"tolerance_stationarity", 1e-7}}
                              : SolverOptions{{"tolerance", 1e-10}});
    solver->setup(*b.ocp);
    OcpTrajectory w = b.initial_guess;
    ASSERT_EQ(solver->solve(w), SolverStatus::Converged) << names[i];
    ASSERT_TRUE(solver->dynamicsMultipliers(nu[i])) << names[i];
    ASSERT_EQ(nu[i].size(), config.dt.size()) << names[i];
  }
  double scale = 0.0, diff = 0.0;
  for (std::size_t k = 0; k < nu[0].size(); ++k) {
    scale = std::max(scale, nu[0][k].cwiseAbs().maxCoeff());
    diff = std::max(diff, (nu[0][k] - nu[1][k]).cwiseAbs().maxCoeff());
  }
  std::printf("largest dynamics multiplier %.3e, sqp - ipopt %.3e\n", scale, diff);
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(diff, 1e-6 * scale);  // measured 1.5e-8 relative
  BuiltProblem b = buildProblem(config);
  SolverHandle nlopt = registry.create("nlopt");
  nlopt->setup(*b.ocp);
  std::vector<VecX> none;
  EXPECT_FALSE(nlopt->dynamicsMultipliers(none));
}
