#pragma once
// The consensus tests' set-up: a shipped problem, built, with a shipped split resolved on
// it, and the centralised solution of the problem by the sqp backend.
#include <gtest/gtest.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/subsystems/split_config.hpp>
#include <sqp_solver.hpp>
#include <string>

namespace dwmpc::consensus_test {

inline std::string configPath(const std::string& rel) { return std::string(DWMPC_CONFIG_DIR) + "/" + rel; }

struct Case {
  explicit Case(const std::string& problem, const std::string& split_file)
      : config(loadProblemConfig(configPath(problem))), built(buildProblem(config)) {
    split = loadSplitConfig(configPath(split_file));
    resolveSplit(split, *built.model, config.contacts);
  }
  OcpTrajectory centralSolution() {
    sqp::SqpSolver s;
    s.setup(*built.ocp);
    OcpTrajectory w = built.initial_guess;
    EXPECT_EQ(s.solve(w), SolverStatus::Converged);
    return w;
  }
  ProblemConfig config;
  BuiltProblem built;
  SplitConfig split;
};

}  // namespace dwmpc::consensus_test
