// The ipopt backend against the sqp backend on the same problems, its options and its
// behaviour on an infeasible problem.
#include <gtest/gtest.h>

#include <dwmpc/config/problem_config.hpp>
#include <ipopt_solver.hpp>
#include <sqp_solver.hpp>

#include "test_helpers.hpp"

using namespace dwmpc;

namespace {

BuiltProblem problem(const std::string& name) {
  return buildProblem(loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/" + name + ".toml"));
}

double solveCost(SubsystemSolver& solver, BuiltProblem& b, SolverStatus& status) {
  solver.setup(*b.ocp);
  OcpTrajectory w = b.initial_guess;
  status = solver.solve(w);
  return solver.statistics().cost;
}

}  // namespace

/// Both backends converge on the problem and agree on the optimal cost within rel_tol.
void expectAgreement(const std::string& name, double rel_tol) {
  BuiltProblem b = problem(name);
  ipopt::IpoptSolver ip;
  sqp::SqpSolver sq;
  SolverStatus s1, s2;
  const double c_ip = solveCost(ip, b, s1), c_sq = solveCost(sq, b, s2);
  ASSERT_EQ(s1, SolverStatus::Converged) << toString(s1);
  ASSERT_EQ(s2, SolverStatus::Converged) << toString(s2);
  EXPECT_LE(ip.statistics().violation, 1e-6);
  EXPECT_LT(std::abs(c_ip - c_sq) / std::abs(c_sq), rel_tol) << c_ip << " vs " << c_sq;
  std::printf("%s: ipopt %.3f s, sqp %.3f s, sqp / ipopt = %.3f\n", name.c_str(),
              ip.statistics().total_seconds, sq.statistics().total_seconds,
              sq.statistics().total_seconds / ip.statistics().total_seconds);
}

TEST(Ipopt, AgreesWithSqpOnStand) { expectAgreement("quadruped_stand", 1e-4); }

TEST(Ipopt, AgreesWithSqpOnTrot) { expectAgreement("quadruped_trot", 1e-3); }

TEST(Ipopt, OptionsAreCheckedByName) {
  ipopt::IpoptSolver ip;
  EXPECT_NO_THROW(ip.setOptions({{"tolerance", 1e-7},
                                 {"max_iterations", 50L},
                                 {"linear_solver", std::string("mumps")},
                                 {"mu_init", 0.01}}));
  for (const SolverOptions& bad :
       {SolverOptions{{"no_such_option", 1.0}}, SolverOptions{{"tol", std::string("x")}},
        SolverOptions{{"max_iterations", -3L}}}) {
    try {
      ip.setOptions(bad);
      ADD_FAILURE() << "accepted " << bad.begin()->first;
    } catch (const SolverError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad.begin()->first + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(Backends, InfeasibleProblemGivesAFailureStatusNotACrash) {
  // Stance feet required 5 m above the ground from the second node on: no torque can do it.
  BuiltProblem b = problem("quadruped_stand");
  auto refs = b.ocp->references();
  for (std::size_t k = 1; k < refs.size(); ++k)
    for (auto& p : refs[k].foot_positions) p.z() = 5.0;
  b.ocp->setReferences(refs);
  ipopt::IpoptSolver ip;
  ip.setOptions({{"max_iterations", 100L}});
  sqp::SqpSolver sq;
  sq.setOptions({{"max_iterations", 60L}});
  for (SubsystemSolver* s : {static_cast<SubsystemSolver*>(&ip), static_cast<SubsystemSolver*>(&sq)}) {
    s->setup(*b.ocp);
    OcpTrajectory w = b.initial_guess;
    const SolverStatus status = s->solve(w);
    EXPECT_NE(status, SolverStatus::Converged) << s->name();
    EXPECT_GT(s->statistics().violation, 1e-3) << s->name();
  }
}
