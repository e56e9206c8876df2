#pragma once
// The project's own backend: SQP with a Gauss-Newton Hessian and a primal-dual interior
// point treatment of the inequalities (slacks and bound duals condensed into each
// node's Hessian), so that every iteration is one KKT factorisation. The equality-
// constrained subproblem is reduced to the Schur complement of the dynamics and node
// equalities, A H^-1 A^T, which is block tridiagonal and positive definite; SuiteSparse
// CHOLMOD factorises it (supernodal LL^T, natural ordering: symbolic analysis once per
// structure, numeric factorisation per iteration), or, with schur_factorization =
// "block_tridiagonal", a dense block Cholesky that exploits the same structure.

#include <Eigen/Cholesky>
#include <dwmpc/solver/subsystem_solver.hpp>
#include <memory>

namespace dwmpc::sqp {

/// How the Schur complement of the equality rows is factorised.
enum class SchurFactorization {
  Cholmod,           // SuiteSparse CHOLMOD, supernodal (the default)
  BlockTridiagonal,  // dense LL^T per node block (no sparse overhead; small blocks)
};

struct SqpSettings {
  double tolerance_violation = 1e-6;
  double tolerance_stationarity = 1e-4;
  double tolerance_complementarity = 1e-6;
  long max_iterations = 100;
  double mu_initial = 1e-1;
  double mu_min = 1e-9;
  double mu_rti = 1e-3;          // barrier parameter of a cold RTI step
  double regularization = 1e-8;  // added to each node's Hessian
  bool line_search = true;
  bool rti_line_search = false;
  long rti_qp_iterations = 1;  // interior-point iterations on the QP of one RTI step
  // Without rti_line_search, an RTI step's linear solve is refined until its residual is
  // below this times the KKT residual of the linearisation point, its stationarity and its
  // constraint rows each against their own (or to round-off).
  double rti_solve_tolerance = 1e-6;
  SchurFactorization schur_factorization = SchurFactorization::Cholmod;
  long print_level = 0;  // 0 silent, 1 a line per iteration, 2 + line search, 3 + KKT accuracy
};

class SqpSolver : public SubsystemSolver {
 public:
  SqpSolver();
  ~SqpSolver() override;
  std::string name() const override { return "sqp"; }
  void setOptions(const SolverOptions& options) override;
  void setup(OcpProblem& problem) override;
  SolverStatus rtiStep(OcpTrajectory& w) override;
  /// Reuses the last real-time step's linearisation, node factors and Schur factor: only
  /// the consensus targets' gradient changes, so the step costs back-solves. Without such a
  /// step to reuse (none yet, a line search, rti_qp_iterations > 1, a shift, a failure) it
  /// takes a real-time step from w.
  SolverStatus resolveStep(OcpTrajectory& w) override;
  SolverStatus solve(OcpTrajectory& w) override;
  void resetWarmStart() override;
  void shiftWarmStart(int nodes) override;
  bool dynamicsMultipliers(std::vector<VecX>& nu) const override;
  const SolverStatistics& statistics() const override { return stats_; }
  const SqpSettings& settings() const { return settings_; }

 private:
  struct Impl;
  SolverStatus iterate(OcpTrajectory& w, int max_iterations, bool line_search, bool rti);
  /// Moves w along dz (line search or not); false when the line search found no point.
  bool takeStep(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha, double alpha_p, double alpha_d,
                bool line_search);
  SqpSettings settings_;
  SolverStatistics stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dwmpc::sqp
