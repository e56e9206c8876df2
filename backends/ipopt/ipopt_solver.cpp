#include "ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <dwmpc/solver/option_reader.hpp>
#include <dwmpc/solver/tangent_nlp.hpp>

namespace dwmpc::ipopt {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// Multipliers of the last run, the dual part of a warm start. The primal part is the
/// trajectory itself: every run's variables are offsets from it.
struct WarmStart {
  std::vector<Number> z_l, z_u, lambda;
  std::vector<int> defect_rows;  // per node k < N, the first row of its dynamics defects
  bool valid(Index n, Index m) const {
    return static_cast<Index>(z_l.size()) == n && static_cast<Index>(lambda.size()) == m;
  }
};

/// The OCP as Ipopt sees it: the tangent-space NLP with its dense node blocks as the
/// sparsity structure (row-major within each block).
class OcpTnlp : public Ipopt::TNLP {
 public:
  OcpTnlp(StageNlp& ocp, const OcpTrajectory& start, SolverStatistics& stats, WarmStart& warm)
      : nlp_(ocp, start), stats_(stats), warm_(warm) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnz_jac = 0;
    nlp_.forEachJacobianBlock([&](int, int, const MatX& B) { nnz_jac += static_cast<Index>(B.size()); },
                              false);
    nnz_h = 0;
    nlp_.forEachHessianBlock(
        [&](int, const MatX& B) { nnz_h += static_cast<Index>(B.rows() * (B.rows() + 1) / 2); }, false);
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = -2e19;
      xu[i] = 2e19;
    }
    nlp_.bounds(gl, gu);
    for (int i = 0; i < nlp_.constraints(); ++i) {
      if (!std::isfinite(gl[i])) gl[i] = -2e19;
      if (!std::isfinite(gu[i])) gu[i] = 2e19;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool init_z, Number* z_l, Number* z_u, Index m,
                          bool init_lambda, Number* lambda) override {
    for (Index i = 0; i < n; ++i) x[i] = 0.0;
    if ((init_z || init_lambda) && !warm_.valid(n, m)) return false;  // run() asks only when valid
    if (init_z) {
      std::copy(warm_.z_l.begin(), warm_.z_l.end(), z_l);
      std::copy(warm_.z_u.begin(), warm_.z_u.end(), z_u);
    }
    if (init_lambda) std::copy(warm_.lambda.begin(), warm_.lambda.end(), lambda);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    if (!nlp_.at(x)) return false;
    f = nlp_.cost();
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    if (!nlp_.at(x)) return false;
    nlp_.gradient(grad);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    if (!nlp_.at(x)) return false;
    nlp_.values(g);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    Index pos = 0;
    if (!values) {
      nlp_.forEachJacobianBlock(
          [&](int r, int c, const MatX& B) {
            for (int i = 0; i < B.rows(); ++i)
              for (int j = 0; j < B.cols(); ++j, ++pos) {
                iRow[pos] = r + i;
                jCol[pos] = c + j;
              }
          },
          false);
      return true;
    }
    if (!nlp_.at(x)) return false;
    nlp_.forEachJacobianBlock([&](int, int, const MatX& B) {
      for (int i = 0; i < B.rows(); ++i)
        for (int j = 0; j < B.cols(); ++j) values[pos++] = B(i, j);
    });
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    Index pos = 0;
    if (!values) {
      nlp_.forEachHessianBlock(
          [&](int off, const MatX& B) {
            for (int i = 0; i < B.rows(); ++i)
              for (int j = 0; j <= i; ++j, ++pos) {
                iRow[pos] = off + i;
                jCol[pos] = off + j;
              }
          },
          false);
      return true;
    }
    if (!nlp_.at(x)) return false;
    nlp_.forEachHessianBlock([&](int, const MatX& B) {
      for (int i = 0; i < B.rows(); ++i)
        for (int j = 0; j <= i; ++j) values[pos++] = obj_factor * B(i, j);
    });
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr, Number inf_du,
                             Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    stats_.iterations = iter;
    stats_.cost_history.push_back(obj);
    stats_.violation_history.push_back(inf_pr);
    stats_.stationarity_history.push_back(inf_du);
    stats_.stationarity = inf_du;
    const auto now = std::chrono::steady_clock::now();
    if (iter > 0) stats_.iteration_seconds.push_back(std::chrono::duration<double>(now - last_).count());
    last_ = now;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l, const Number* z_u,
                         Index m, const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    warm_.z_l.assign(z_l, z_l + n);
    warm_.z_u.assign(z_u, z_u + n);
    warm_.lambda.assign(lambda, lambda + m);
    warm_.defect_rows = nlp_.defectRows();
    nlp_.at(x);
    stats_.cost = nlp_.cost();
    stats_.violation = nlp_.evaluation().violation();
  }

  const OcpTrajectory& result() const { return nlp_.trajectory(); }
  Index variables() const { return nlp_.variables(); }
  Index constraints() const { return nlp_.constraints(); }

 private:
  TangentNlp nlp_;
  SolverStatistics& stats_;
  WarmStart& warm_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

struct IpoptSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  StageNlp* ocp = nullptr;
  long max_iterations = 200;
  bool warm_start = true;  // reuse the last run's multipliers when the structure is the same
  double warm_mu = 1e-4;   // barrier parameter of a warm-started run
  WarmStart warm;
  bool have_warm = false;
};

IpoptSolver::IpoptSolver() : impl_(std::make_unique<Impl>()) {
  auto& o = *impl_->app->Options();
  o.SetNumericValue("tol", 1e-8);
  o.SetNumericValue("constr_viol_tol", 1e-8);
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetStringValue("hessian_constant", "no");
  o.SetStringValue("mu_strategy", "adaptive");
}

IpoptSolver::~IpoptSolver() = default;

void IpoptSolver::setOptions(const SolverOptions& options) {
  auto& o = *impl_->app->Options();
  for (const auto& [key, value] : options) {
    const std::string name = key == "tolerance" ? "tol" : key == "max_iterations" ? "max_iter" : key;
    const OptionReader v("ipopt", key, value);
    if (key == "warm_start") {
      impl_->warm_start = v.flag();
      continue;
    }
    if (key == "warm_mu") {
      impl_->warm_mu = v.positiveNumber();
      continue;
    }
    if (name == "max_iter") {
      impl_->max_iterations = v.integerAtLeast(1);
      continue;
    }
    bool ok = false;
    if (auto d = std::get_if<double>(&value))
      ok = o.SetNumericValue(name, *d, true, true);
    else if (auto l = std::get_if<long>(&value))
      ok = o.SetIntegerValue(name, static_cast<Index>(*l), true, true) ||
           o.SetNumericValue(name, static_cast<double>(*l), true, true);
    else if (auto s = std::get_if<std::string>(&value))
      ok = o.SetStringValue(name, *s, true, true);
    else if (auto b = std::get_if<bool>(&value))
      ok = o.SetStringValue(name, *b ? "yes" : "no", true, true);
    if (!ok)
      throw SolverError("ipopt option '" + key +
                        "': unknown to Ipopt, or a value of the wrong type or range");
  }
}

void IpoptSolver::setup(StageNlp& problem) {
  impl_->ocp = &problem;
  resetWarmStart();
  if (impl_->app->Initialize() != Ipopt::Solve_Succeeded) throw SolverError("ipopt: initialisation failed");
}

SolverStatus IpoptSolver::rtiStep(OcpTrajectory& w) { return run(w, 1); }
SolverStatus IpoptSolver::solve(OcpTrajectory& w) { return run(w, impl_->max_iterations); }

SolverStatus IpoptSolver::run(OcpTrajectory& w, long max_iterations) {
  stats_ = SolverStatistics();
  if (!impl_->ocp) return SolverStatus::NotSetUp;
  const auto t0 = std::chrono::steady_clock::now();
  auto& o = *impl_->app->Options();
  o.SetIntegerValue("max_iter", static_cast<Index>(max_iterations));
  Ipopt::SmartPtr<OcpTnlp> nlp = new OcpTnlp(*impl_->ocp, w, stats_, impl_->warm);
  {
    // Warm: the last run's multipliers, a small barrier and small pushes off the bounds, so
    // that a run near the solution (an RTI step, a consensus iteration) starts near it.
    const bool warm =
        impl_->warm_start && impl_->have_warm && impl_->warm.valid(nlp->variables(), nlp->constraints());
    o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    o.SetNumericValue("mu_init", warm ? impl_->warm_mu : 0.1);
    for (const char* push :
         {"warm_start_bound_push", "warm_start_mult_bound_push", "warm_start_slack_bound_push"})
      o.SetNumericValue(push, warm ? 1e-6 : 1e-3);
  }
  Ipopt::ApplicationReturnStatus r;
  try {
    r = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  } catch (...) {
    return SolverStatus::NumericalError;
  }
  stats_.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  impl_->have_warm = r == Ipopt::Solve_Succeeded || r == Ipopt::Solved_To_Acceptable_Level ||
                     r == Ipopt::Maximum_Iterations_Exceeded;
  switch (r) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      w = nlp->result();
      return max_iterations == 1 ? SolverStatus::StepTaken : SolverStatus::Converged;
    case Ipopt::Maximum_Iterations_Exceeded:
      w = nlp->result();
      return max_iterations == 1 ? SolverStatus::StepTaken : SolverStatus::MaxIterations;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation:
      return SolverStatus::LineSearchFailed;
    case Ipopt::Invalid_Number_Detected:
      return SolverStatus::NumericalError;
    default:
      return SolverStatus::LinearSolveFailed;
  }
}

bool IpoptSolver::dynamicsMultipliers(std::vector<VecX>& nu) const {
  // Ipopt's Lagrangian is f + g^T lambda, as the interface asks.
  const Impl& m = *impl_;
  if (!m.ocp) return false;
  const int N = m.ocp->horizon(), nx = m.ocp->nx();
  nu.assign(N, VecX::Zero(nx));
  if (static_cast<int>(m.warm.defect_rows.size()) != N) return true;  // no run yet
  for (int k = 0; k < N; ++k)
    nu[k] = Eigen::Map<const VecX>(m.warm.lambda.data() + m.warm.defect_rows[k], nx);
  return true;
}

void IpoptSolver::resetWarmStart() {
  impl_->have_warm = false;
  impl_->warm = WarmStart();
}

}  // namespace dwmpc::ipopt
