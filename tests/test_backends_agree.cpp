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
