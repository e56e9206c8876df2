#pragma once
// NLopt's SLSQP (LD_SLSQP) as a backend. Transcription: multiple shooting with every
// node's state and controls as variables (tangent offsets, TangentNlp), the dynamics
// defects, initial state and node equalities as one equality mconstraint, the two-sided
// path constraints split into one-sided inequalities. SLSQP is dense: each iteration
// solves a least-squares QP in O((n + m)^3) with n = N (nx + nu) + nx variables, so it is
// practical on short horizons only (the quadruped stand with N <= 10 takes seconds);
// setup() refuses horizons beyond max_nodes (option, default 12).

#include <dwmpc/solver/subsystem_solver.hpp>

namespace dwmpc::nlopt_backend {

class NloptSlsqpSolver : public SubsystemSolver {
 public:
  std::string name() const override { return "nlopt"; }
  /// max_iterations (evaluations), tolerance (relative cost change), xtol (relative step),
  /// constraint_tolerance, max_nodes.
  void setOptions(const SolverOptions& options) override;
  void setup(StageNlp& problem) override;
  SolverStatus rtiStep(OcpTrajectory& w) override { return run(w, 2); }
  SolverStatus solve(OcpTrajectory& w) override { return run(w, max_iterations_); }
  void resetWarmStart() override {}
  const SolverStatistics& statistics() const override { return stats_; }

 private:
  SolverStatus run(OcpTrajectory& w, long evaluations);
  StageNlp* problem_ = nullptr;
  SolverStatistics stats_;
  long max_iterations_ = 500, max_nodes_ = 12;
  double tolerance_ = 1e-10, xtol_ = 1e-10, constraint_tolerance_ = 1e-8;
};

}  // namespace dwmpc::nlopt_backend
