#pragma once
// The interface every NLP backend implements, so that any backend can serve any
// subsystem (or the whole body). A backend sees the problem as a stage-structured NLP
// (stage_nlp.hpp): nothing of robots, splits or ADMM. Backends live in shared libraries
// that the registry loads at run time (solver_registry.hpp).

#include <dwmpc/solver/stage_nlp.hpp>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

// The version of this interface's binary layout (its virtual functions): a backend plugin
// reports the version it was built against and the registry refuses any other. Bump it
// with every change to SubsystemSolver or to the data it passes. 2: shiftWarmStart,
// 3: resolveStep, 4: dynamicsMultipliers, 5: setup on a StageNlp, resolveStep given the
// gradient change, setDiagnosticSink, 6: a node's constraint arrays in kept storage.
#define DWMPC_PLUGIN_ABI_VERSION 6

namespace dwmpc {

/// Outcomes of a solve or an RTI step. Failures are statuses, not exceptions: a control
/// loop must survive them.
enum class SolverStatus {
  Converged,          // tolerances met
  StepTaken,          // one RTI step done (no convergence claim)
  MaxIterations,      // iteration limit reached first
  LineSearchFailed,   // no acceptable step along the search direction
  LinearSolveFailed,  // KKT system not factorisable (rank-deficient constraints, infeasible QP)
  NumericalError,     // NaN or Inf in the problem or the iterate
  NotSetUp,           // setup() missing or failed
};
const char* toString(SolverStatus status);
inline bool isFailure(SolverStatus s) {
  return s != SolverStatus::Converged && s != SolverStatus::StepTaken && s != SolverStatus::MaxIterations;
}

/// Per-solve statistics. iteration_seconds has one entry per iteration; the cost and
/// violation histories one per iterate, the start first where the backend sees it (sqp
/// and Ipopt: iterations + 1 entries; NLopt counts each evaluation as an iteration).
struct SolverStatistics {
  int iterations = 0;
  double cost = 0.0;
  double violation = 0.0;        // max constraint violation
  double stationarity = 0.0;     // scaled max |gradient of the Lagrangian|; < 0: not computed
  double complementarity = 0.0;  // < 0: not computed (e.g. the sqp backend's real-time steps)
  double total_seconds = 0.0;
  std::vector<double> iteration_seconds, cost_history, violation_history, stationarity_history;
};

/// Options by name, as read from TOML. Backends reject unknown names and wrong types.
using SolverOption = std::variant<bool, long, double, std::string>;
using SolverOptions = std::map<std::string, SolverOption>;

/// Bad options or a backend that cannot handle a problem (raised by setOptions/setup).
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Receives a backend's diagnostic lines (without their newline).
using DiagnosticSink = std::function<void(const std::string& line)>;

class SubsystemSolver {
 public:
  virtual ~SubsystemSolver() = default;
  virtual std::string name() const = 0;
  /// Throws SolverError naming the option that is unknown, mistyped or out of range.
  virtual void setOptions(const SolverOptions& options) = 0;
  /// Analyses the problem's structure (sizes, sparsity). Call again when it changes.
  virtual void setup(StageNlp& problem) = 0;
  /// One warm-started Newton step on w (real-time iteration).
  virtual SolverStatus rtiStep(OcpTrajectory& w) = 0;
  /// The last rtiStep again, from the same linearisation point, with the cost's gradient
  /// there changed by gradient_change (N + 1 vectors, nz(k) each) and its Hessian as it
  /// was: the linear terms changed (an ADMM iteration's new duals and consensus), so a
  /// backend that keeps the linearisation and its factorisation re-solves with a
  /// back-solve. w is overwritten by the new step from that point. A backend that keeps no
  /// linearisation takes a new real-time step from w instead (the default): the problem's
  /// evaluation already holds the new terms.
  virtual SolverStatus resolveStep(OcpTrajectory& w, const std::vector<VecX>& gradient_change) {
    (void)gradient_change;
    return rtiStep(w);
  }
  /// Iterates on w to tolerance or the iteration limit.
  virtual SolverStatus solve(OcpTrajectory& w) = 0;
  /// Forget multipliers and barrier state (the next call starts cold).
  virtual void resetWarmStart() = 0;
  /// Receding horizon: the trajectory moved forward by `nodes` (node k is old node
  /// k + nodes, the last node repeated); the internal warm start (slacks, multipliers)
  /// should move with it. A backend that cannot shift forgets it.
  virtual void shiftWarmStart(int nodes) {
    (void)nodes;
    resetWarmStart();
  }
  /// The multipliers nu_k of the dynamics defects (N vectors of nx, with the Lagrangian
  /// f + sum_k nu_k^T defect_k) of the current iterate, zero before the first step: the
  /// consensus engine prices the other subsystems' motion with them (exchanged
  /// sensitivities). false: this backend does not provide them (the default).
  virtual bool dynamicsMultipliers(std::vector<VecX>& nu) const {
    (void)nu;
    return false;
  }
  /// Where the diagnostics go that the backend's print level asks for, one line per call,
  /// possibly from the thread that solves; empty: the backend's default (stdout). A backend
  /// without diagnostics ignores it (the default).
  virtual void setDiagnosticSink(DiagnosticSink sink) { (void)sink; }
  /// Of the last call; after rtiStep, those of the point the step was taken from (its
  /// linearisation point: evaluating the new point would cost 15-30 % of the step).
  virtual const SolverStatistics& statistics() const = 0;
};

}  // namespace dwmpc
