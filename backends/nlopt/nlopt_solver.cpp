#include "nlopt_solver.hpp"

#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <dwmpc/solver/option_reader.hpp>
#include <dwmpc/solver/tangent_nlp.hpp>

namespace dwmpc::nlopt_backend {

namespace {

/// The NLP with its constraints split the way NLopt wants them.
struct Problem {
  TangentNlp nlp;
  std::vector<int> eq, upper, lower;  // rows of g: equalities, finite upper bounds, finite lower bounds
  VecX lo, hi, g;
  MatX J;  // dense Jacobian of g
  SolverStatistics* stats;
  std::chrono::steady_clock::time_point last;

  Problem(StageNlp& ocp, const OcpTrajectory& start, SolverStatistics* s) : nlp(ocp, start), stats(s) {
    const int m = nlp.constraints();
    lo.resize(m);
    hi.resize(m);
    g.resize(m);
    nlp.bounds(lo.data(), hi.data());
    for (int i = 0; i < m; ++i) {
      if (lo[i] == hi[i]) {
        eq.push_back(i);
        continue;
      }
      if (std::isfinite(hi[i])) upper.push_back(i);
      if (std::isfinite(lo[i])) lower.push_back(i);
    }
    J.resize(m, nlp.variables());
    last = std::chrono::steady_clock::now();
  }

  bool refresh(const double* x, bool jacobian) {
    if (!nlp.at(x)) return false;
    nlp.values(g.data());
    if (jacobian) {
      J.setZero();
      nlp.forEachJacobianBlock([&](int r, int c, const MatX& B) { J.block(r, c, B.rows(), B.cols()) = B; });
    }
    return true;
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  if (!p->nlp.at(x)) return HUGE_VAL;
  if (grad) p->nlp.gradient(grad);
  const auto now = std::chrono::steady_clock::now();
  p->stats->iteration_seconds.push_back(std::chrono::duration<double>(now - p->last).count());
  p->last = now;
  p->stats->cost_history.push_back(p->nlp.cost());
  p->stats->violation_history.push_back(p->nlp.evaluation().violation());
  ++p->stats->iterations;
  (void)n;
  return p->nlp.cost();
}

void equalities(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->refresh(x, grad != nullptr);
  for (unsigned r = 0; r < m; ++r) {
    const int i = p->eq[r];
    result[r] = p->g[i] - p->lo[i];
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[r * n + j] = p->J(i, j);
  }
}

void inequalities(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  p->refresh(x, grad != nullptr);
  unsigned r = 0;
  for (int i : p->upper) {  // g - hi <= 0
    result[r] = p->g[i] - p->hi[i];
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[r * n + j] = p->J(i, j);
    ++r;
  }
  for (int i : p->lower) {  // lo - g <= 0
    result[r] = p->lo[i] - p->g[i];
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[r * n + j] = -p->J(i, j);
    ++r;
  }
  (void)m;
}

}  // namespace

void NloptSlsqpSolver::setOptions(const SolverOptions& options) {
  for (const auto& [key, value] : options) {
    const OptionReader v("nlopt", key, value);
    if (key == "max_iterations")
      max_iterations_ = v.integerAtLeast(1);
    else if (key == "max_nodes")
      max_nodes_ = v.integerAtLeast(1);
    else if (key == "tolerance")
      tolerance_ = v.positiveNumber();
    else if (key == "xtol")
      xtol_ = v.positiveNumber();
    else if (key == "constraint_tolerance")
      constraint_tolerance_ = v.positiveNumber();
    else
      throw SolverError("nlopt: unknown option '" + key +
                        "' (known: max_iterations, max_nodes, tolerance, xtol, constraint_tolerance)");
  }
}

void NloptSlsqpSolver::setup(StageNlp& problem) {
  if (problem.horizon() > max_nodes_)
    throw SolverError("nlopt: SLSQP is dense; a horizon of " + std::to_string(problem.horizon()) +
                      " nodes is beyond max_nodes = " + std::to_string(max_nodes_) +
                      " (raise it with the option max_nodes if you accept minutes per solve)");
  problem_ = &problem;
}

SolverStatus NloptSlsqpSolver::run(OcpTrajectory& w, long evaluations) {
  stats_ = SolverStatistics();
  if (!problem_) return SolverStatus::NotSetUp;
  const auto t0 = std::chrono::steady_clock::now();
  Problem p(*problem_, w, &stats_);
  const unsigned n = static_cast<unsigned>(p.nlp.variables());
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
  nlopt_set_min_objective(opt, objective, &p);
  std::vector<double> tol_eq(p.eq.size(), constraint_tolerance_),
      tol_in(p.upper.size() + p.lower.size(), constraint_tolerance_);
  nlopt_add_equality_mconstraint(opt, static_cast<unsigned>(p.eq.size()), equalities, &p, tol_eq.data());
  if (!tol_in.empty())
    nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(tol_in.size()), inequalities, &p,
                                     tol_in.data());
  nlopt_set_ftol_rel(opt, tolerance_);
  nlopt_set_xtol_rel(opt, xtol_);
  nlopt_set_maxeval(opt, static_cast<int>(evaluations));
  std::vector<double> x(n, 0.0);
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(opt, x.data(), &f);
  nlopt_destroy(opt);
  p.nlp.at(x.data());
  stats_.cost = p.nlp.cost();
  stats_.violation = p.nlp.evaluation().violation();
  stats_.stationarity = -1.0;  // SLSQP does not expose its multipliers through NLopt
  stats_.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r < 0)
    return r == NLOPT_ROUNDOFF_LIMITED ? SolverStatus::LineSearchFailed : SolverStatus::NumericalError;
  w = p.nlp.trajectory();
  if (evaluations <= 2) return SolverStatus::StepTaken;
  if (r == NLOPT_MAXEVAL_REACHED) return SolverStatus::MaxIterations;
  // NLopt stops on small steps too; only a feasible point counts as converged.
  return stats_.violation <= 1e-6 ? SolverStatus::Converged : SolverStatus::LineSearchFailed;
}

}  // namespace dwmpc::nlopt_backend
