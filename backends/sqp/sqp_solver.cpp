#include "sqp_solver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "condensed_kkt.hpp"
#include "filter_line_search.hpp"
#include "interior_point.hpp"
#include "library_threads.hpp"
#include "optimality.hpp"
#include "rti_linearisation.hpp"
#include "sqp_diagnostics.hpp"
#include "sqp_workspace.hpp"
#include "step_flops.hpp"

namespace dwmpc::sqp {

SqpSolver::SqpSolver() : impl_(std::make_unique<SqpWorkspace>()) {}
SqpSolver::~SqpSolver() = default;

void SqpSolver::setOptions(const SolverOptions& options) { settings_ = withOptions(settings_, options); }

void SqpSolver::setup(StageNlp& problem) {
  if (settings_.limit_library_threads) limitLibraryThreads();
  DiagnosticSink sink = std::move(impl_->diagnostics);  // the user's, whatever the problem
  impl_ = std::make_unique<SqpWorkspace>();
  impl_->diagnostics = std::move(sink);
  impl_->ocp = &problem;
  impl_->N = problem.horizon();
  impl_->nx = problem.nx();
  impl_->nodes.assign(problem.horizon() + 1, NodeWorkspace());
  impl_->mu = settings_.mu_initial;
}

const StepProfile& SqpSolver::profile() const { return impl_->profile; }
StepFlops SqpSolver::stepFlops() const { return countStepFlops(*impl_); }

void SqpSolver::setDiagnosticSink(DiagnosticSink sink) { impl_->diagnostics = std::move(sink); }

void SqpSolver::resetWarmStart() {
  if (!impl_->ocp) return;
  impl_->last_rti.valid = false;
  impl_->warm = false;
  impl_->nu.setZero();
  impl_->mu = settings_.mu_initial;
  impl_->theta_max = -1.0;
}

void SqpSolver::shiftWarmStart(int nodes) {
  if (!impl_ || !impl_->ocp || !impl_->warm) return;
  SqpWorkspace& m = *impl_;
  m.last_rti.valid = false;  // its nodes moved
  // Slacks, bound duals and equality multipliers move with their nodes; the last control
  // node repeats like the trajectory does, and node N (state only) keeps its own. Where a
  // node's rows change with the new references, partition() starts its slacks afresh.
  for (int shift = 0; shift < nodes && m.N >= 2; ++shift) {
    // Multipliers: each node's from the next one's, where the sizes agree (node 0 also
    // carries the initial-state rows: its multipliers keep their size), read from a copy.
    m.nu_before_shift = m.nu;
    for (int k = 0; k + 1 < m.N; ++k) {
      const NodeWorkspace &to = m.nodes[k], &from = m.nodes[k + 1];
      if (from.m == to.m) m.nu.segment(to.offset, to.m) = m.nu_before_shift.segment(from.offset, from.m);
    }
    // The rest moves down by copies into each node's own storage (kept at the largest
    // size it held: no allocation once every node has seen each phase of the gait).
    for (int k = 0; k + 1 < m.N; ++k) m.nodes[k].warmStart() = m.nodes[k + 1].warmStart();
  }
}

bool SqpSolver::dynamicsMultipliers(std::vector<VecX>& nu) const {
  const SqpWorkspace& m = *impl_;
  if (!m.ocp) return false;
  nu.resize(m.N);  // the caller's storage, kept from call to call
  for (VecX& nk : nu) nk.setZero(m.ocp->nx());
  if (!m.warm || m.nu.size() == 0) return true;  // no step yet
  for (int k = 0; k < m.N; ++k) nu[k] = m.nu.segment(m.nodes[k].offset + m.nodes[k].m - m.nx, m.nx);
  return true;
}

SolverStatus SqpSolver::rtiStep(OcpTrajectory& w) {
  if (!impl_->warm) impl_->mu = settings_.mu_rti;
  return iterate(w, 1, settings_.rti_line_search, true);
}

SolverStatus SqpSolver::resolveStep(OcpTrajectory& w, const std::vector<VecX>& gradient_change) {
  if (!impl_->ocp) return SolverStatus::NotSetUp;
  SqpWorkspace& m = *impl_;
  if (!m.last_rti.valid) return rtiStep(w);
  if (static_cast<int>(gradient_change.size()) != m.N + 1)
    throw std::invalid_argument("SqpSolver::resolveStep: expected one gradient change per node");
  m.last_rti.valid = false;  // again below once the step is taken
  const auto t_start = std::chrono::steady_clock::now();
  m.profile = StepProfile();
  std::vector<KeptVector>& delta_gp = m.delta_gp;
  restoreLinearisation(m, gradient_change, delta_gp);
  if (!resolveCondensedKkt(m, m.ev, delta_gp)) return SolverStatus::LinearSolveFailed;
  double alpha_p = 1.0, alpha_d = 1.0;
  slackSteps(m, m.ev, alpha_p, alpha_d);
  std::vector<VecX>& dz = m.step_out;
  dz.resize(m.N + 1);
  for (int k = 0; k <= m.N; ++k) dz[k] = m.nodes[k].dz;
  w = m.last_rti.point;
  takeStep(w, dz, alpha_p, alpha_p, alpha_d, false);
  m.last_rti.valid = true;
  // The statistics stay those of the linearisation point, as after the step it repeats.
  stats_.total_seconds = secondsSince(t_start);
  return SolverStatus::StepTaken;
}

SolverStatus SqpSolver::solve(OcpTrajectory& w) {
  return iterate(w, static_cast<int>(settings_.max_iterations), settings_.line_search, false);
}

void SqpSolver::clearStatistics() {
  // Fresh statistics in the histories' storage: a real-time step allocates nothing once warm.
  SolverStatistics fresh;
  fresh.iteration_seconds.swap(stats_.iteration_seconds);
  fresh.cost_history.swap(stats_.cost_history);
  fresh.violation_history.swap(stats_.violation_history);
  fresh.stationarity_history.swap(stats_.stationarity_history);
  for (auto* history :
       {&fresh.iteration_seconds, &fresh.cost_history, &fresh.violation_history, &fresh.stationarity_history})
    history->clear();
  stats_ = std::move(fresh);
}

SolverStatus SqpSolver::iterate(OcpTrajectory& w, int max_iterations, bool line_search, bool rti) {
  clearStatistics();
  if (!impl_->ocp) return SolverStatus::NotSetUp;
  if (settings_.limit_library_threads) limitLibraryThreads();  // OpenMP's dynamic mode is per calling thread
  SqpWorkspace& m = *impl_;
  if (!m.schur || m.schur_kind != settings_.schur_factorization) {
    m.schur = makeSchurFactor(settings_.schur_factorization);
    m.schur_kind = settings_.schur_factorization;
  }
  m.forcing_tolerance = rti && !settings_.rti_line_search ? settings_.rti_solve_tolerance : 0.0;
  const auto t_start = std::chrono::steady_clock::now();
  SolverStatus status = SolverStatus::MaxIterations;
  m.last_rti.valid = false;

  for (int it = 0;; ++it) {
    // A real-time iteration ends with its step: evaluating the new point would only serve
    // the statistics (the next call linearises afresh, with new parameters), at 15-30 % of
    // the step's time. Its statistics are those of the linearisation point.
    if (rti && it >= max_iterations) {
      status = SolverStatus::StepTaken;
      break;
    }
    const auto t_it = std::chrono::steady_clock::now();
    if (!measureIterate(w, rti, it)) {
      status = SolverStatus::NumericalError;
      break;
    }
    if (!rti && stats_.violation <= settings_.tolerance_violation &&
        stats_.stationarity <= settings_.tolerance_stationarity &&
        stats_.complementarity <= settings_.tolerance_complementarity) {
      status = SolverStatus::Converged;
      break;
    }
    if (it >= max_iterations) {
      status = rti ? SolverStatus::StepTaken : SolverStatus::MaxIterations;
      break;
    }
    // Barrier update (monotone): tighten once the barrier problem is solved well enough.
    // Violation and stationarity already within the final tolerances count as solved:
    // otherwise a stationarity floor above 10 mu (but below its tolerance) holds mu, and
    // the complementarity can never reach its own tolerance.
    const bool barrier_solved =
        std::max(stats_.violation - settings_.tolerance_violation, 0.0) <= 10.0 * m.mu &&
        std::max(stats_.stationarity - settings_.tolerance_stationarity, 0.0) <= 10.0 * m.mu &&
        stats_.complementarity <= 10.0 * m.mu;
    if (!rti && barrier_solved) m.mu = std::max(settings_.mu_min, std::min(0.2 * m.mu, std::pow(m.mu, 1.5)));
    if (const auto failed = step(w, line_search, rti)) {
      status = *failed;
      break;
    }
    stats_.iterations = it + 1;
    stats_.iteration_seconds.push_back(secondsSince(t_it));
  }
  stats_.total_seconds = secondsSince(t_start);
  return status;
}

bool SqpSolver::measureIterate(const OcpTrajectory& w, bool rti, int iteration) {
  SqpWorkspace& m = *impl_;
  const auto t_start = std::chrono::steady_clock::now();
  m.profile = StepProfile();  // of the step from this iterate
  m.ocp->evaluate(w, m.ev);
  if (!m.ev.ok()) return false;
  partition(m, m.ev);
  m.warm = true;
  for (int k = 0; k <= m.N; ++k) assembleEqualities(m, k, m.ev);
  m.profile.evaluate_seconds = secondsSince(t_start);
  stats_.cost = m.ev.cost;
  stats_.violation = m.ev.violation();
  // A real-time iteration tests no convergence: it skips these two passes over the nodes
  // (-1: not computed) unless it prints them.
  const bool measure_optimality = !rti || settings_.print_level > 0;
  stats_.stationarity = measure_optimality ? stationarity(m, m.ev) : -1.0;
  stats_.complementarity = measure_optimality ? complementarity(m, m.ev) : -1.0;
  stats_.cost_history.push_back(stats_.cost);
  stats_.violation_history.push_back(stats_.violation);
  stats_.stationarity_history.push_back(stats_.stationarity);
  if (settings_.print_level > 0)
    diagnostic(m, "sqp %3d  cost %.6e  viol %.2e  stat %.2e  compl %.2e  mu %.1e", iteration, stats_.cost,
               stats_.violation, stats_.stationarity, stats_.complementarity, m.mu);
  return true;
}

std::optional<SolverStatus> SqpSolver::step(OcpTrajectory& w, bool line_search, bool rti) {
  SqpWorkspace& m = *impl_;
  if (!condense(m, m.ev, settings_.regularization)) {
    if (settings_.print_level > 0) diagnostic(m, "sqp: a node Hessian is not positive definite");
    return SolverStatus::LinearSolveFailed;
  }
  if (!solveCondensedKkt(m, m.ev)) {
    if (settings_.print_level > 0) diagnostic(m, "sqp: the Schur complement is not positive definite");
    return SolverStatus::LinearSolveFailed;
  }
  if (settings_.print_level > 2) printStepAccuracy(m);
  double alpha_p = 1.0, alpha_d = 1.0;
  slackSteps(m, m.ev, alpha_p, alpha_d);
  std::vector<VecX>& dz = m.step_out;
  dz.resize(m.N + 1);
  for (int k = 0; k <= m.N; ++k) dz[k] = m.nodes[k].dz;
  if (rti && settings_.rti_qp_iterations > 1) {
    // Solve the QP of this linearisation further before moving: more interior-point
    // iterations on the linear model (cost gradient g + H dz, constraints c + C dz,
    // defects d + D dz), then one full step. One IP iteration alone is cut short by the
    // fraction to the boundary whenever the active set changes (a contact switch, a
    // push), and the plan would lag the robot.
    solveQp(m, m.ev, dz, alpha_p, alpha_d, static_cast<int>(settings_.rti_qp_iterations),
            settings_.regularization);
    m.ocp->retract(w, dz, 1.0);
    if (settings_.print_level > 1)
      diagnostic(m, "      QP: last alpha primal %.3e dual %.3e", alpha_p, alpha_d);
    return std::nullopt;
  }
  if (rti && !line_search) keepLinearisation(m, w);
  if (!takeStep(w, dz, alpha_p, alpha_p, alpha_d, line_search)) return SolverStatus::LineSearchFailed;
  return std::nullopt;
}

bool SqpSolver::takeStep(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha, double alpha_p,
                         double alpha_d, bool line_search) {
  SqpWorkspace& m = *impl_;
  // Filter line search, or (real-time iterations) the step cut to the fraction to the
  // boundary only; then the slacks and their duals follow.
  if (line_search) {
    if (!filterLineSearch(m, w, dz, alpha, settings_.print_level > 1)) return false;
  } else {
    m.ocp->retract(w, dz, alpha);
  }
  if (settings_.print_level > 1)
    diagnostic(m, "      alpha primal %.3e (max %.3e) dual %.3e", alpha, alpha_p, alpha_d);
  acceptSlacks(m, alpha, alpha_d);
  return true;
}

}  // namespace dwmpc::sqp
