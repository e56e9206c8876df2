#pragma once
// Ipopt (Debian's coinor-libipopt-dev, 3.11 with MUMPS) as a backend: a TNLP adapter over
// the flattened NLP (flat_nlp.hpp). Variables are tangent offsets from the trajectory the
// solve starts at, so the base orientation is handled on SO(3) with the chain rule
// (right Jacobian); Jacobians are exact and the Hessian is the cost's Gauss-Newton one.

#include <dwmpc/solver/subsystem_solver.hpp>
#include <memory>

namespace dwmpc::ipopt {

class IpoptSolver : public SubsystemSolver {
 public:
  IpoptSolver();
  ~IpoptSolver() override;
  std::string name() const override { return "ipopt"; }
  /// tolerance, max_iterations, linear_solver, print_level, and any Ipopt option by its
  /// own name (an option Ipopt does not know is an error naming it). Ours: warm_start
  /// (default true: a run reuses the last run's multipliers when the problem's structure
  /// is the same) and warm_mu (1e-4: mu_init of a warm run; mu_init applies to cold runs).
  void setOptions(const SolverOptions& options) override;
  void setup(StageNlp& problem) override;
  SolverStatus rtiStep(OcpTrajectory& w) override;
  SolverStatus solve(OcpTrajectory& w) override;
  void resetWarmStart() override;
  bool dynamicsMultipliers(std::vector<VecX>& nu) const override;
  const SolverStatistics& statistics() const override { return stats_; }

 private:
  SolverStatus run(OcpTrajectory& w, long max_iterations);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SolverStatistics stats_;
};

}  // namespace dwmpc::ipopt
