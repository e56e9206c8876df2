#pragma once
// The project's own backend: SQP with a Gauss-Newton Hessian and a primal-dual interior
// point treatment of the inequalities (slacks and bound duals condensed into each
// node's Hessian), so that every iteration is one KKT factorisation. The equality-
// constrained subproblem is reduced to the Schur complement of the dynamics and node
// equalities, A H^-1 A^T, which is block tridiagonal and positive definite; SuiteSparse
// CHOLMOD factorises it (supernodal LL^T, natural ordering: symbolic analysis once per
// structure, numeric factorisation per iteration), or, with schur_factorization =
// "block_tridiagonal", a dense block Cholesky that exploits the same structure.
//
// This file holds the iteration; each concern has a file of its own beside it:
// sqp_settings (options), sqp_workspace (state kept between calls), interior_point,
// condensed_kkt and schur_factor (the linear solve), filter_line_search, optimality,
// rti_linearisation (the re-solve of a kept step), library_threads, sqp_diagnostics.

#include <dwmpc/solver/subsystem_solver.hpp>
#include <memory>
#include <optional>

#include "sqp_settings.hpp"
#include "step_profile.hpp"

namespace dwmpc::sqp {

struct SqpWorkspace;

class SqpSolver : public SubsystemSolver {
 public:
  SqpSolver();
  ~SqpSolver() override;
  std::string name() const override { return "sqp"; }
  void setOptions(const SolverOptions& options) override;
  void setup(StageNlp& problem) override;
  SolverStatus rtiStep(OcpTrajectory& w) override;
  /// Reuses the last real-time step's linearisation, node factors and Schur factor: only
  /// the consensus targets' gradient changes, so the step costs back-solves. Without such a
  /// step to reuse (none yet, a line search, rti_qp_iterations > 1, a shift, a failure) it
  /// takes a real-time step from w.
  SolverStatus resolveStep(OcpTrajectory& w, const std::vector<VecX>& gradient_change) override;
  SolverStatus solve(OcpTrajectory& w) override;
  void resetWarmStart() override;
  void setDiagnosticSink(DiagnosticSink sink) override;
  void shiftWarmStart(int nodes) override;
  bool dynamicsMultipliers(std::vector<VecX>& nu) const override;
  const SolverStatistics& statistics() const override { return stats_; }
  const SqpSettings& settings() const { return settings_; }
  /// The last step's phases: their seconds and their linear algebra's operations.
  const StepProfile& profile() const;
  StepFlops stepFlops() const;

 private:
  SolverStatus iterate(OcpTrajectory& w, int max_iterations, bool line_search, bool rti);
  /// Evaluates w, partitions its rows and measures it into stats_; false when the
  /// evaluation is not finite.
  bool measureIterate(const OcpTrajectory& w, bool rti, int iteration);
  /// The step at the evaluated iterate, applied to w; a status when it failed.
  std::optional<SolverStatus> step(OcpTrajectory& w, bool line_search, bool rti);
  void clearStatistics();
  /// Moves w along dz (line search or not); false when the line search found no point.
  bool takeStep(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha, double alpha_p, double alpha_d,
                bool line_search);
  SqpSettings settings_;
  SolverStatistics stats_;
  std::unique_ptr<SqpWorkspace> impl_;
};

}  // namespace dwmpc::sqp
