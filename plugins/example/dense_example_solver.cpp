// An example third-party backend: Gauss-Newton steps on the whole KKT system assembled
// densely (fine for short horizons only), equalities exact, inequalities as a quadratic
// penalty on their violation whose weight grows tenfold whenever the steps have settled
// but the inequalities are still violated. It shows the full plugin contract: options
// with errors, setup, RTI step, solve, statistics, failure statuses.
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <dwmpc/plugin.hpp>

namespace {

using namespace dwmpc;

class DenseExampleSolver : public SubsystemSolver {
 public:
  std::string name() const override { return "dense_example"; }

  void setOptions(const SolverOptions& options) override {
    for (const auto& [key, value] : options) {
      const double* d = std::get_if<double>(&value);
      const long* l = std::get_if<long>(&value);
      if (key == "max_iterations" && l && *l > 0)
        max_iterations_ = *l;
      else if (key == "penalty" && d && *d > 0)
        penalty_ = *d;
      else if (key == "tolerance" && d && *d > 0)
        tolerance_ = *d;
      else
        throw SolverError("dense_example: bad option '" + key +
                          "' (known: max_iterations > 0, penalty > 0, tolerance > 0)");
    }
  }

  void setup(StageNlp& problem) override {
    if (problem.horizon() > 20)
      throw SolverError("dense_example: horizons above 20 nodes are too large for a dense KKT");
    problem_ = &problem;
  }

  SolverStatus rtiStep(OcpTrajectory& w) override { return run(w, 1); }
  SolverStatus solve(OcpTrajectory& w) override { return run(w, max_iterations_); }
  void resetWarmStart() override {}
  const SolverStatistics& statistics() const override { return stats_; }

 private:
  SolverStatus run(OcpTrajectory& w, long iterations) {
    last_step_ = 1e9;
    stats_ = SolverStatistics();
    if (!problem_) return SolverStatus::NotSetUp;
    const auto t0 = std::chrono::steady_clock::now();
    StageNlp& p = *problem_;
    const int N = p.horizon();
    std::vector<int> offset(N + 2, 0);
    for (int k = 0; k <= N; ++k) offset[k + 1] = offset[k] + p.nz(k);
    OcpEvaluation e;
    double penalty = penalty_;
    for (long it = 0;; ++it) {
      const auto t_it = std::chrono::steady_clock::now();
      p.evaluate(w, e);
      if (!e.ok()) return SolverStatus::NumericalError;
      stats_.cost = e.cost;
      stats_.violation = e.violation();
      stats_.cost_history.push_back(e.cost);
      stats_.violation_history.push_back(stats_.violation);
      if (iterations > 1 && it > 0 && last_step_ <= 1e-6) {
        if (stats_.violation <= tolerance_) break;
        penalty *= 10.0;  // settled but infeasible: tighten the penalty
        if (penalty > 1e12) return SolverStatus::LineSearchFailed;
      }
      if (it >= iterations) return iterations == 1 ? SolverStatus::StepTaken : SolverStatus::MaxIterations;
      std::vector<Eigen::VectorXd> dz;
      if (!penaltyNewtonStep(e, offset, penalty, dz)) return SolverStatus::LinearSolveFailed;
      p.retract(w, dz, 1.0);
      last_step_ = 0.0;
      for (const Eigen::VectorXd& d : dz) last_step_ = std::max(last_step_, d.cwiseAbs().maxCoeff());
      stats_.iterations = static_cast<int>(it + 1);
      stats_.iteration_seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_it).count());
    }
    stats_.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return SolverStatus::Converged;
  }

  /// The Newton step of the penalised problem: the equalities (initial state, node
  /// equalities, dynamics) as rows of one dense KKT system, violated inequalities as
  /// quadratic penalties. offset[k]: node k's first variable in the stacked vector.
  bool penaltyNewtonStep(const OcpEvaluation& e, const std::vector<int>& offset, double penalty,
                         std::vector<Eigen::VectorXd>& dz) const {
    const StageNlp& p = *problem_;
    const int N = p.horizon(), nx = p.nx(), nz = offset[N + 1];
    std::vector<Eigen::VectorXd> arows;
    std::vector<double> res;
    auto addRow = [&](const Eigen::VectorXd& row, double r) {
      arows.push_back(row);
      res.push_back(r);
    };
    for (int i = 0; i < nx; ++i) {
      Eigen::VectorXd row = Eigen::VectorXd::Zero(nz);
      row.segment(offset[0], nx) = e.initial_defect_z.row(i).transpose();
      addRow(row, e.initial_defect[i]);
    }
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nz, nz);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(nz);
    for (int k = 0; k <= N; ++k) {
      const NodeEvaluation& n = e.nodes[k];
      H.block(offset[k], offset[k], p.nz(k), p.nz(k)) = n.hessian;
      g.segment(offset[k], p.nz(k)) = n.gradient;
      for (int i = 0; i < n.c.size(); ++i) {
        const Eigen::VectorXd cz = n.c_z.row(i).transpose();
        if (n.lower[i] == n.upper[i]) {
          Eigen::VectorXd row = Eigen::VectorXd::Zero(nz);
          row.segment(offset[k], p.nz(k)) = cz;
          addRow(row, n.c[i] - n.lower[i]);
          continue;
        }
        const double excess = n.c[i] > n.upper[i]   ? n.c[i] - n.upper[i]
                              : n.c[i] < n.lower[i] ? n.c[i] - n.lower[i]
                                                    : 0.0;
        if (excess == 0.0) continue;
        H.block(offset[k], offset[k], p.nz(k), p.nz(k)) += penalty * cz * cz.transpose();
        g.segment(offset[k], p.nz(k)) += penalty * excess * cz;
      }
      if (k < N) {
        for (int i = 0; i < nx; ++i) {
          Eigen::VectorXd row = Eigen::VectorXd::Zero(nz);
          row.segment(offset[k], p.nz(k)) = n.defect_z.row(i).transpose();
          row.segment(offset[k + 1], nx) = n.defect_next.row(i).transpose();
          addRow(row, n.defect[i]);
        }
      }
    }
    const int m = static_cast<int>(arows.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nz + m, nz + m);
    Eigen::VectorXd rhs(nz + m);
    K.topLeftCorner(nz, nz) = H + 1e-8 * Eigen::MatrixXd::Identity(nz, nz);
    for (int i = 0; i < m; ++i) {
      K.block(nz + i, 0, 1, nz) = arows[i].transpose();
      K.block(0, nz + i, nz, 1) = arows[i];
      rhs[nz + i] = -res[i];
    }
    rhs.head(nz) = -g;
    const Eigen::VectorXd sol = K.partialPivLu().solve(rhs);
    if (!sol.allFinite()) return false;
    dz.resize(N + 1);
    for (int k = 0; k <= N; ++k) dz[k] = sol.segment(offset[k], p.nz(k));
    return true;
  }

  StageNlp* problem_ = nullptr;
  SolverStatistics stats_;
  long max_iterations_ = 80;
  double penalty_ = 1e4, tolerance_ = 1e-6, last_step_ = 1e9;
};

}  // namespace

DWMPC_REGISTER_BACKEND(DenseExampleSolver, "dense_example")
