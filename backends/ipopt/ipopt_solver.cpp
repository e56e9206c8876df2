#include "ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>

namespace dwmpc::ipopt {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// The OCP as Ipopt sees it. Structure: dense node blocks (rows of a node's path
/// constraints and defects against that node's, and the next node's state, variables).
class OcpTnlp : public Ipopt::TNLP {
 public:
  OcpTnlp(OcpProblem& ocp, const OcpTrajectory& start, SolverStatistics& stats)
      : ocp_(ocp), start_(start), current_(start), stats_(stats) {
    const int N = ocp.horizon();
    offset_.assign(N + 2, 0);
    for (int k = 0; k <= N; ++k) offset_[k + 1] = offset_[k] + ocp.nz(k);
    ocp_.evaluate(start_, eval_);  // row counts of the path constraints (fixed for this solve)
    rows_.assign(N + 1, 0);
    for (int k = 0; k <= N; ++k) rows_[k] = static_cast<int>(eval_.nodes[k].c.size());
    dz_.resize(N + 1);
    for (int k = 0; k <= N; ++k) dz_[k] = VecX::Zero(ocp.nz(k));
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    const int N = ocp_.horizon(), nx = ocp_.nx();
    n = offset_[N + 1];
    m = nx;
    nnz_jac = nx * nx;
    nnz_h = 0;
    for (int k = 0; k <= N; ++k) {
      const int nz = ocp_.nz(k);
      m += rows_[k] + (k < N ? nx : 0);
      nnz_jac += rows_[k] * nz + (k < N ? nx * (nz + nx) : 0);
      nnz_h += nz * (nz + 1) / 2;
    }
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = -2e19;
      xu[i] = 2e19;
    }
    const int N = ocp_.horizon(), nx = ocp_.nx();
    int row = 0;
    for (int i = 0; i < nx; ++i, ++row) gl[row] = gu[row] = 0.0;
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_[k]; ++i, ++row) {
        gl[row] = std::isfinite(eval_.nodes[k].lower[i]) ? eval_.nodes[k].lower[i] : -2e19;
        gu[row] = std::isfinite(eval_.nodes[k].upper[i]) ? eval_.nodes[k].upper[i] : 2e19;
      }
      if (k < N)
        for (int i = 0; i < nx; ++i, ++row) gl[row] = gu[row] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = 0.0;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    if (!update(n, x, new_x)) return false;
    f = eval_.cost;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override {
    if (!update(n, x, new_x)) return false;
    for (int k = 0; k <= ocp_.horizon(); ++k) {
      const VecX g = chain(k).transpose() * eval_.nodes[k].gradient;
      for (int i = 0; i < g.size(); ++i) grad[offset_[k] + i] = g[i];
    }
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index, Number* g) override {
    if (!update(n, x, new_x)) return false;
    const int N = ocp_.horizon(), nx = ocp_.nx();
    int row = 0;
    for (int i = 0; i < nx; ++i) g[row++] = eval_.initial_defect[i];
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_[k]; ++i) g[row++] = eval_.nodes[k].c[i];
      if (k < N)
        for (int i = 0; i < nx; ++i) g[row++] = eval_.nodes[k].defect[i];
    }
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    const int N = ocp_.horizon(), nx = ocp_.nx();
    if (!values) {  // structure: dense node blocks, row-major within each block
      Index pos = 0, row = 0;
      auto block = [&](int r0, int rows, int c0, int cols) {
        for (int i = 0; i < rows; ++i)
          for (int j = 0; j < cols; ++j, ++pos) {
            iRow[pos] = r0 + i;
            jCol[pos] = c0 + j;
          }
      };
      block(0, nx, 0, nx);
      row = nx;
      for (int k = 0; k <= N; ++k) {
        block(row, rows_[k], offset_[k], ocp_.nz(k));
        row += rows_[k];
        if (k < N) {
          block(row, nx, offset_[k], ocp_.nz(k));
          block(row, nx, offset_[k + 1], nx);
          row += nx;
        }
      }
      return true;
    }
    if (!update(n, x, new_x)) return false;
    Index pos = 0;
    auto block = [&](const MatX& B) {
      for (int i = 0; i < B.rows(); ++i)
        for (int j = 0; j < B.cols(); ++j) values[pos++] = B(i, j);
    };
    block(eval_.initial_defect_z * chain(0).topLeftCorner(nx, nx));
    for (int k = 0; k <= N; ++k) {
      const MatX T = chain(k);
      block(eval_.nodes[k].c_z * T);
      if (k < N) {
        block(eval_.nodes[k].defect_z * T);
        block(eval_.nodes[k].defect_next * chain(k + 1).topLeftCorner(nx, nx));
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    const int N = ocp_.horizon();
    Index pos = 0;
    if (!values) {
      for (int k = 0; k <= N; ++k)
        for (int i = 0; i < ocp_.nz(k); ++i)
          for (int j = 0; j <= i; ++j, ++pos) {
            iRow[pos] = offset_[k] + i;
            jCol[pos] = offset_[k] + j;
          }
      return true;
    }
    if (!update(n, x, new_x)) return false;
    for (int k = 0; k <= N; ++k) {
      const MatX T = chain(k);
      const MatX H = obj_factor * (T.transpose() * eval_.nodes[k].hessian * T);
      for (int i = 0; i < H.rows(); ++i)
        for (int j = 0; j <= i; ++j) values[pos++] = H(i, j);
    }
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

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    update(n, x, true);
    stats_.cost = eval_.cost;
    stats_.violation = eval_.violation();
  }

  const OcpTrajectory& result() const { return current_; }

 private:
  /// The trajectory at offsets x from the start, evaluated.
  bool update(Index, const Number* x, bool new_x) {
    if (!new_x && evaluated_) return eval_.ok();
    for (int k = 0; k <= ocp_.horizon(); ++k)
      for (int i = 0; i < ocp_.nz(k); ++i) dz_[k][i] = x[offset_[k] + i];
    current_ = start_;
    ocp_.retract(current_, dz_, 1.0);
    ocp_.evaluate(current_, eval_);
    evaluated_ = true;
    return eval_.ok();
  }

  /// d(local tangent at the current point) / d(offset from the start) for node k: the
  /// identity but for the base rotation, where it is the right Jacobian of SO(3).
  MatX chain(int k) const {
    MatX T = MatX::Identity(ocp_.nz(k), ocp_.nz(k));
    if (ocp_.model().nbase_v > 0) T.block<3, 3>(3, 3) = rightJacobianSO3(dz_[k].segment<3>(3));
    return T;
  }

  OcpProblem& ocp_;
  OcpTrajectory start_, current_;
  SolverStatistics& stats_;
  OcpEvaluation eval_;
  std::vector<int> offset_, rows_;
  std::vector<VecX> dz_;
  bool evaluated_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

struct IpoptSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  OcpProblem* ocp = nullptr;
  long max_iterations = 200;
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
    if (name == "max_iter") {
      const long* l = std::get_if<long>(&value);
      if (!l || *l < 1) throw SolverError("ipopt option 'max_iterations': expected an integer >= 1");
      impl_->max_iterations = *l;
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

void IpoptSolver::setup(OcpProblem& problem) {
  impl_->ocp = &problem;
  if (impl_->app->Initialize() != Ipopt::Solve_Succeeded) throw SolverError("ipopt: initialisation failed");
}

SolverStatus IpoptSolver::rtiStep(OcpTrajectory& w) { return run(w, 1); }
SolverStatus IpoptSolver::solve(OcpTrajectory& w) { return run(w, impl_->max_iterations); }

SolverStatus IpoptSolver::run(OcpTrajectory& w, long max_iterations) {
  stats_ = SolverStatistics();
  if (!impl_->ocp) return SolverStatus::NotSetUp;
  const auto t0 = std::chrono::steady_clock::now();
  impl_->app->Options()->SetIntegerValue("max_iter", static_cast<Index>(max_iterations));
  Ipopt::SmartPtr<OcpTnlp> nlp = new OcpTnlp(*impl_->ocp, w, stats_);
  Ipopt::ApplicationReturnStatus r;
  try {
    r = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  } catch (...) {
    return SolverStatus::NumericalError;
  }
  stats_.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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

}  // namespace dwmpc::ipopt
