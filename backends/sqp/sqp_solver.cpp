#include "sqp_solver.hpp"

#include <cholmod.h>
#include <dlfcn.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include "block_tridiagonal_cholesky.hpp"

namespace dwmpc::sqp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

/// Debian's CHOLMOD runs its supernodal updates on a fixed four OpenMP threads and
/// OpenBLAS on its own pool; on a small machine, and with subsystems already solved in
/// parallel, those threads contend (hundreds of futex waits per iteration, about a third
/// of the wall time). OpenMP's dynamic mode lets the runtime shrink the team to what the
/// machine has free; BLAS runs single-threaded. The symbols are looked up at run time
/// because which OpenMP and BLAS CHOLMOD uses is the system's choice.
void limitLibraryThreads() {
  using SetInt = void (*)(int);
  if (auto set = reinterpret_cast<SetInt>(dlsym(RTLD_DEFAULT, "omp_set_dynamic"))) set(1);
  if (auto set = reinterpret_cast<SetInt>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <typename T>
T optionAs(const std::string& key, const SolverOption& v) {
  if constexpr (std::is_same_v<T, double>) {
    if (auto d = std::get_if<double>(&v)) return *d;
    if (auto l = std::get_if<long>(&v)) return static_cast<double>(*l);
    throw SolverError("sqp option '" + key + "': expected a number");
  } else if constexpr (std::is_same_v<T, long>) {
    if (auto l = std::get_if<long>(&v)) return *l;
    throw SolverError("sqp option '" + key + "': expected an integer");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto t = std::get_if<std::string>(&v)) return *t;
    throw SolverError("sqp option '" + key + "': expected a string");
  } else {
    if (auto b = std::get_if<bool>(&v)) return *b;
    throw SolverError("sqp option '" + key + "': expected true or false");
  }
}

}  // namespace

/// Everything that depends on the problem's structure, kept between calls (warm start).
struct SqpSolver::Impl {
  /// An equality row on one control variable alone (a swing foot's force component held
  /// at zero): the variable is eliminated from the node's KKT block instead of carried with
  /// a row of its own, which shrinks both the node factor and the Schur complement.
  struct FixedVariable {
    int row = 0, var = 0;  // constraint row, variable of the node
    double coefficient = 1.0;
    bool operator==(const FixedVariable& o) const { return row == o.row && var == o.var; }
  };
  struct Node {
    std::vector<int> eq, in;  // path-constraint rows: equalities, inequalities
    // The nonzero columns of each inequality row at the last condense(), inequality j's in
    // in_cols[in_start[j] .. in_start[j + 1]): the rows are sparse (bounds, friction, one
    // leg's velocity), and the slack steps need only these entries.
    std::vector<int> in_start, in_cols;
    std::vector<FixedVariable> fixed;         // the equalities that fix a control variable
    std::vector<int> kept;                    // the other equalities: rows of A
    VecX fixed_step, nu_fixed, nu_fixed_new;  // the fixed variables' steps, their rows' multipliers
    VecX s, zl, zu;                           // slacks of the inequalities and their bound duals
    VecX ds, dzl, dzu;
    /// The warm start that shiftWarmStart() moves from node to node (the multipliers of the
    /// equality rows apart: they live in one vector).
    auto warmStart() { return std::tie(eq, in, fixed, nu_fixed, s, zl, zu); }
    MatX Ht, A;  // condensed Hessian and equality Jacobian on this node
    // The same with the variables reordered as (u, x), so that the previous node's
    // dynamics rows touch only the last block: their Schur factor is then L_xx^-1 D^T.
    std::vector<int> perm;  // permuted position -> original variable
    /// perm as Eigen indices: an indexed view over a std::vector copies it to the heap,
    /// over a Map it does not.
    Eigen::Map<const Eigen::ArrayXi> permutation() const {
      return Eigen::Map<const Eigen::ArrayXi>(perm.data(), static_cast<Eigen::Index>(perm.size()));
    }
    MatX Hp, Ap, V, Ux;  // P Ht P^T, A P^T, V = L^-1 Ap^T, Ux = L_xx^-1 D_{k-1}^T
    // Hp = L L^T, L in the lower triangle. The cost couples no control with a state (and
    // the inequality rows touch one or the other), so Hp is usually block diagonal in
    // (u, x): then L is too, and each block is factorised and solved apart.
    MatX L;
    int free = 0;        // controls left in the factor: the (u) block's size
    bool split = false;  // Hp has no (x, u) entries
    // Empty blocks are skipped: Eigen's kernels bind references to their null data.
    template <typename M>
    void solveL(M&& x) const {  // x <- L^-1 x
      if (x.size() == 0) return;
      if (split) {
        const int s = static_cast<int>(L.rows()) - free;
        if (free > 0)
          L.topLeftCorner(free, free).triangularView<Eigen::Lower>().solveInPlace(x.topRows(free));
        if (s > 0) L.bottomRightCorner(s, s).triangularView<Eigen::Lower>().solveInPlace(x.bottomRows(s));
      } else {
        L.triangularView<Eigen::Lower>().solveInPlace(x);
      }
    }
    template <typename M>
    void solveLt(M&& x) const {  // x <- L^-T x
      if (x.size() == 0) return;
      if (split) {
        const int s = static_cast<int>(L.rows()) - free;
        if (free > 0)
          L.topLeftCorner(free, free)
              .triangularView<Eigen::Lower>()
              .transpose()
              .solveInPlace(x.topRows(free));
        if (s > 0)
          L.bottomRightCorner(s, s).triangularView<Eigen::Lower>().transpose().solveInPlace(x.bottomRows(s));
      } else {
        L.triangularView<Eigen::Lower>().transpose().solveInPlace(x);
      }
    }
    VecX gp, rp;  // gradient and equality residuals with the fixed steps taken
    VecX gt, dz, r;
    int m = 0, offset = 0;  // equality rows of this group (kept) and their offset
    int nz = 0;             // variables of the node; perm.size() of them stay in the factor
  };

  OcpProblem* ocp = nullptr;
  int N = 0, nx = 0;
  std::vector<Node> nodes;
  OcpEvaluation ev, trial, qp;
  VecX nu, nu_new, rhs;
  std::vector<VecX> step;            // the last solve's step per node, reordered as (u, x)
  std::vector<VecX> start_residual;  // its stationarity rows at the step zero, per node
  double start_constraints = 0.0;    // and its largest constraint residual there
  bool warm = false;
  double mu = 0.1;
  double dual_regularization = 1e-13;
  double theta_max = -1.0;     // filter's upper bound on infeasibility, set at the first step  // keeps Y
                               // definite when constraints are nearly dependent
  std::vector<int> structure;  // sizes that the symbolic factorisation was made for
  std::vector<char> is_fixed;  // scratch: per variable of a node
  std::vector<FixedVariable> fixed_before;  // scratch: a node's fixed variables before partition()
  MatX Ykk, Ynext;                          // scratch
  // Scratch of a step, kept so that a real-time step allocates nothing once warm.
  std::vector<int> eq_scratch, in_scratch;
  std::vector<VecX> kkt_g, kkt_r, delta_step, step_out, delta_gp;
  std::vector<VecX> change_scratch;
  VecX delta_nu, nu_before_shift;

  bool block_factorization = false;  // SchurFactorization::BlockTridiagonal
  static constexpr double kRefinementTolerance =
      1e-13;                       // KKT residual after refinement, relative to the data
  double forcing_tolerance = 0.0;  // > 0: or relative to the KKT residual at the start
  BlockTridiagonalCholesky block_factor;
  std::vector<MatX> diagonal_blocks, below_blocks;
  std::vector<VecX> block_rhs;
  std::vector<VecX> w_scratch;  // backsolve: L^-1 g per node

  /// The last real-time step's linearisation point and the warm start it was taken with,
  /// for resolveStep: the nodes still hold that step's factors.
  struct Linearisation {
    bool valid = false;
    OcpTrajectory point;
    std::vector<VecX> s, zl, zu, nu_fixed;  // per node
    VecX nu;
    std::vector<VecX> target_gradient;  // OcpProblem::consensusTargetGradient there
  } last_rti;

  void keepLinearisation(const OcpTrajectory& w) {
    Linearisation& l = last_rti;
    l.point = w;
    l.s.resize(N + 1);
    l.zl.resize(N + 1);
    l.zu.resize(N + 1);
    l.nu_fixed.resize(N + 1);
    l.target_gradient.resize(N + 1);
    for (int k = 0; k <= N; ++k) {
      l.s[k] = nodes[k].s;
      l.zl[k] = nodes[k].zl;
      l.zu[k] = nodes[k].zu;
      l.nu_fixed[k] = nodes[k].nu_fixed;
      ocp->consensusTargetGradient(k, w, l.target_gradient[k]);
    }
    l.nu = nu;
    l.valid = true;
  }

  /// Back at the kept linearisation point with the consensus targets' new gradient: the
  /// warm start restored, the gradients moved by the change (the Hessian does not change).
  void restoreLinearisation(std::vector<VecX>& delta_gp) {
    Linearisation& l = last_rti;
    change_scratch.resize(N + 1);  // per node: the last node has no controls, a shared one
    delta_gp.resize(N + 1);        // would be reallocated
    for (int k = 0; k <= N; ++k) {
      Node& n = nodes[k];
      VecX& change = change_scratch[k];
      n.s = l.s[k];
      n.zl = l.zl[k];
      n.zu = l.zu[k];
      n.nu_fixed = l.nu_fixed[k];
      ocp->consensusTargetGradient(k, l.point, change);
      change -= l.target_gradient[k];
      l.target_gradient[k] += change;
      ev.nodes[k].gradient += change;
      n.gt += change;
      delta_gp[k] = change(n.permutation());
      n.gp += delta_gp[k];
    }
    nu = l.nu;
  }

  cholmod_common cc;
  cholmod_sparse* Y = nullptr;
  cholmod_factor* L = nullptr;
  cholmod_dense *B = nullptr, *Xsol = nullptr, *Ywork = nullptr, *Ework = nullptr;

  Impl() {
    limitLibraryThreads();
    cholmod_start(&cc);
    cc.nmethods = 1;
    cc.method[0].ordering = CHOLMOD_NATURAL;  // the block-tridiagonal order is already banded
    cc.postorder = 0;
    cc.supernodal = CHOLMOD_SUPERNODAL;
    cc.print = 0;
  }
  ~Impl() {
    freeFactorisation();
    cholmod_finish(&cc);
  }
  void freeFactorisation() {
    if (Y) cholmod_free_sparse(&Y, &cc);
    if (L) cholmod_free_factor(&L, &cc);
    if (B) cholmod_free_dense(&B, &cc);
    if (Xsol) cholmod_free_dense(&Xsol, &cc);
    if (Ywork) cholmod_free_dense(&Ywork, &cc);
    if (Ework) cholmod_free_dense(&Ework, &cc);
  }

  int dynRows(int k) const { return k < N ? nx : 0; }
  int initRows(int k) const { return k == 0 ? nx : 0; }

  /// Splits each node's path constraints into equalities and inequalities; (re)starts
  /// slacks where the split changed or no warm start exists.
  void partition(const OcpEvaluation& e) {
    for (int k = 0; k <= N; ++k) {
      Node& n = nodes[k];
      const NodeEvaluation& ne = e.nodes[k];
      std::vector<int>& eq = eq_scratch;
      std::vector<int>& in = in_scratch;
      eq.clear();
      in.clear();
      for (int i = 0; i < ne.c.size(); ++i) (ne.lower[i] == ne.upper[i] ? eq : in).push_back(i);
      const bool changed = eq != n.eq || in != n.in;
      n.eq = eq;
      n.in = in;
      n.nz = ocp->nz(k);
      fixed_before = n.fixed;  // a copy into the scratch: each node keeps its own storage
      findFixedVariables(n, ne);
      if (n.fixed != fixed_before || !warm) n.nu_fixed = VecX::Zero(static_cast<int>(n.fixed.size()));
      n.m = initRows(k) + static_cast<int>(n.kept.size()) + dynRows(k);
      if (changed || !warm) initSlacks(n, ne);
    }
    int off = 0;
    for (auto& n : nodes) {
      n.offset = off;
      off += n.m;
    }
    if (nu.size() != off) nu = VecX::Zero(off);
  }

  /// Splits the node's equalities into rows that fix one control variable and the rest;
  /// the variables left in the factor are ordered (free controls, state).
  void findFixedVariables(Node& n, const NodeEvaluation& ne) {
    n.fixed.clear();
    n.kept.clear();
    is_fixed.assign(n.nz, 0);
    for (int i : n.eq) {
      int var = -1, count = 0;
      const auto row = ne.c_z.row(i);
      for (int a = 0; a < n.nz && count < 2; ++a)
        if (row[a] != 0.0) {
          var = a;
          ++count;
        }
      if (count == 1 && var >= nx && !is_fixed[var]) {
        is_fixed[var] = 1;
        n.fixed.push_back({i, var, row[var]});
      } else {
        n.kept.push_back(i);
      }
    }
    n.perm.clear();
    for (int a = nx; a < n.nz; ++a)
      if (!is_fixed[a]) n.perm.push_back(a);
    for (int a = 0; a < nx; ++a) n.perm.push_back(a);
  }

  void initSlacks(Node& n, const NodeEvaluation& ne) {
    const int m = static_cast<int>(n.in.size());
    n.s.resize(m);
    n.zl.resize(m);
    n.zu.resize(m);
    for (int j = 0; j < m; ++j) {
      const int i = n.in[j];
      const double lo = ne.lower[i], hi = ne.upper[i];
      double margin = 1e-2 * std::max(1.0, std::max(std::isfinite(lo) ? std::abs(lo) : 0.0,
                                                    std::isfinite(hi) ? std::abs(hi) : 0.0));
      if (std::isfinite(lo) && std::isfinite(hi)) margin = std::min(margin, 0.25 * (hi - lo));
      double s = ne.c[i];
      if (std::isfinite(lo)) s = std::max(s, lo + margin);
      if (std::isfinite(hi)) s = std::min(s, hi - margin);
      n.s[j] = s;
      n.zl[j] = std::isfinite(lo) ? mu / (s - lo) : 0.0;
      n.zu[j] = std::isfinite(hi) ? mu / (hi - s) : 0.0;
    }
  }

  /// Equality rows of group k on z_k (A) and their residuals (r).
  void assembleEqualities(int k, const OcpEvaluation& e) {
    Node& n = nodes[k];
    const NodeEvaluation& ne = e.nodes[k];
    n.A.setZero(n.m, n.nz);
    n.r.resize(n.m);
    int row = 0;
    if (k == 0) {
      n.A.block(0, 0, nx, nx) = e.initial_defect_z;
      n.r.head(nx) = e.initial_defect;
      row = nx;
    }
    for (int i : n.kept) {
      n.A.row(row) = ne.c_z.row(i);
      n.r[row++] = ne.c[i] - ne.lower[i];
    }
    if (k < N) {
      n.A.bottomRows(nx) = ne.defect_z;
      n.r.tail(nx) = ne.defect;
    }
  }

  /// Max |dL/dz| scaled as Ipopt does, with the current multipliers.
  double stationarity(const OcpEvaluation& e) {
    double worst = 0.0, mult_sum = 0.0;
    int mult_count = 0;
    for (int k = 0; k <= N; ++k) {
      Node& n = nodes[k];
      VecX g = e.nodes[k].gradient;
      g.noalias() += n.A.transpose() * nu.segment(n.offset, n.m);
      if (k > 0) {
        const Node& p = nodes[k - 1];
        g.head(nx).noalias() += e.nodes[k - 1].defect_next.transpose() * nu.segment(p.offset + p.m - nx, nx);
      }
      for (std::size_t j = 0; j < n.fixed.size(); ++j)
        g[n.fixed[j].var] += n.fixed[j].coefficient * n.nu_fixed[j];
      for (std::size_t j = 0; j < n.in.size(); ++j) {
        const double y = n.zu[j] - n.zl[j];
        g.noalias() += y * e.nodes[k].c_z.row(n.in[j]).transpose();
        mult_sum += std::abs(n.zl[j]) + std::abs(n.zu[j]);
        mult_count += 2;
      }
      worst = std::max(worst, g.cwiseAbs().maxCoeff());
    }
    mult_sum += nu.cwiseAbs().sum();
    mult_count += static_cast<int>(nu.size());
    const double smax = 100.0;
    const double sd = std::max(smax, mult_sum / std::max(1, mult_count)) / smax;
    return worst / sd;
  }

  double complementarity(const OcpEvaluation& e) const {
    double worst = 0.0;
    for (int k = 0; k <= N; ++k) {
      const Node& n = nodes[k];
      for (std::size_t j = 0; j < n.in.size(); ++j) {
        const int i = n.in[j];
        if (std::isfinite(e.nodes[k].lower[i]))
          worst = std::max(worst, n.zl[j] * (n.s[j] - e.nodes[k].lower[i]));
        if (std::isfinite(e.nodes[k].upper[i]))
          worst = std::max(worst, n.zu[j] * (e.nodes[k].upper[i] - n.s[j]));
      }
    }
    return worst;
  }

  /// Hp = L L^T in place in n.L, block by block when the controls and the state decouple.
  bool factorNode(Node& n) const {
    const int size = static_cast<int>(n.Hp.rows());
    n.free = size - nx;
    n.split = n.free > 0 && n.Hp.bottomLeftCorner(nx, n.free).isZero(0.0);
    n.L = n.Hp;
    auto factor = [](auto&& block) {
      if (block.rows() == 0) return true;
      Eigen::LLT<Eigen::Ref<MatX>> llt(block);
      return llt.info() == Eigen::Success;
    };
    if (!n.split) return factor(n.L);
    return factor(n.L.topLeftCorner(n.free, n.free)) && factor(n.L.bottomRightCorner(nx, nx));
  }

  /// Condensed node Hessians and gradients with the barrier terms; their factors.
  bool condense(const OcpEvaluation& e, double regularization) {
    for (int k = 0; k <= N; ++k) {
      Node& n = nodes[k];
      const NodeEvaluation& ne = e.nodes[k];
      n.Ht = ne.hessian;
      n.Ht.diagonal().array() += regularization;
      n.gt = ne.gradient;
      n.in_start.clear();
      n.in_cols.clear();
      for (std::size_t j = 0; j < n.in.size(); ++j) {
        const int i = n.in[j];
        const double lo = ne.lower[i], hi = ne.upper[i];
        double sigma = 0.0, shift = 0.0;
        if (std::isfinite(lo)) {
          const double tl = n.s[j] - lo;
          sigma += n.zl[j] / tl;
          shift -= mu / tl;
        }
        if (std::isfinite(hi)) {
          const double tu = hi - n.s[j];
          sigma += n.zu[j] / tu;
          shift += mu / tu;
        }
        // Rows are sparse: update only their entries.
        const auto ci = ne.c_z.row(i);
        const int first = static_cast<int>(n.in_cols.size());
        n.in_start.push_back(first);
        for (int a = 0; a < n.nz; ++a)
          if (ci[a] != 0.0) n.in_cols.push_back(a);
        const double gi = shift + sigma * (ne.c[i] - n.s[j]);
        for (std::size_t p = first; p < n.in_cols.size(); ++p) {
          const int a = n.in_cols[p];
          n.gt[a] += gi * ci[a];
          for (std::size_t q = first; q < n.in_cols.size(); ++q)
            n.Ht(a, n.in_cols[q]) += sigma * ci[a] * ci[n.in_cols[q]];
        }
      }
      n.in_start.push_back(static_cast<int>(n.in_cols.size()));
      // The fixed variables take their step now; the rest reordered as (u, x).
      n.fixed_step.resize(static_cast<int>(n.fixed.size()));
      const auto P = n.permutation();
      n.gp = n.gt(P);
      n.rp = n.r;
      for (std::size_t j = 0; j < n.fixed.size(); ++j) {
        const FixedVariable& f = n.fixed[j];
        const double step = -(ne.c[f.row] - ne.lower[f.row]) / f.coefficient;
        n.fixed_step[j] = step;
        if (step == 0.0) continue;
        n.gp.noalias() += step * n.Ht(P, f.var);
        n.rp.noalias() += step * n.A.col(f.var);
      }
      n.Hp = n.Ht(P, P);
      n.Ap = n.A(Eigen::all, P);
      if (!factorNode(n)) return false;
      // With Hp = L L^T the Schur blocks are V^T V, Ux^T Ux and V_x^T Ux.
      n.V = n.Ap.transpose();
      n.solveL(n.V);
      if (k > 0) {
        n.Ux = e.nodes[k - 1].defect_next.transpose();
        n.L.bottomRightCorner(nx, nx).triangularView<Eigen::Lower>().solveInPlace(n.Ux);
      }
    }
    return true;
  }

  /// Builds the CSC pattern of the lower triangle of Y and its symbolic factorisation.
  void analyse() {
    freeFactorisation();
    std::size_t nnz = 0;
    for (int k = 0; k <= N; ++k) {
      const int m = nodes[k].m;
      nnz += static_cast<std::size_t>(m) * (m + 1) / 2;
      if (k < N) nnz += static_cast<std::size_t>(nx) * nodes[k + 1].m;
    }
    const int n = static_cast<int>(nu.size());
    Y = cholmod_allocate_sparse(n, n, nnz, 1, 1, -1, CHOLMOD_REAL, &cc);
    auto* p = static_cast<int*>(Y->p);
    auto* i = static_cast<int*>(Y->i);
    std::size_t pos = 0;
    int col = 0;
    for (int k = 0; k <= N; ++k) {
      const Node& g = nodes[k];
      for (int a = 0; a < g.m; ++a, ++col) {
        p[col] = static_cast<int>(pos);
        for (int b = a; b < g.m; ++b) i[pos++] = g.offset + b;
        if (k < N && a >= g.m - nx)
          for (int b = 0; b < nodes[k + 1].m; ++b) i[pos++] = nodes[k + 1].offset + b;
      }
    }
    p[col] = static_cast<int>(pos);
    L = cholmod_analyze(Y, &cc);
    B = cholmod_zeros(n, 1, CHOLMOD_REAL, &cc);
    structure.clear();
    for (const auto& g : nodes) structure.push_back(g.m);
  }

  /// Y's blocks from the node factors: diagonal V^T V (+ Ux^T Ux of the next node on the
  /// dynamics rows), below the diagonal V_x^T Ux (rows of group k+1, columns of group k's
  /// dynamics rows). Both factorisations read the diagonal block's lower triangle only, so
  /// only that is formed (a symmetric rank update: a third fewer operations than the
  /// product at these sizes).
  void schurBlocks(int k, MatX& diagonal, MatX& below) const {
    const Node& g = nodes[k];
    diagonal.setZero(g.m, g.m);
    if (g.V.size()) diagonal.selfadjointView<Eigen::Lower>().rankUpdate(g.V.transpose());
    if (k < N) {
      const Node& h = nodes[k + 1];
      if (h.Ux.size())
        diagonal.bottomRightCorner(nx, nx).selfadjointView<Eigen::Lower>().rankUpdate(h.Ux.transpose());
      below.noalias() = h.V.bottomRows(nx).transpose() * h.Ux;
    }
    diagonal.diagonal().array() += dual_regularization;
  }

  /// Factorises Y: false when it is not positive definite.
  bool factorizeSchur() {
    if (block_factorization) {
      diagonal_blocks.resize(N + 1);
      below_blocks.resize(N);
      for (int k = 0; k <= N; ++k) schurBlocks(k, diagonal_blocks[k], k < N ? below_blocks[k] : Ynext);
      return block_factor.factorize(diagonal_blocks, below_blocks, nx);
    }
    std::vector<int> now;
    for (const auto& g : nodes) now.push_back(g.m);
    if (!L || now != structure) analyse();
    auto* x = static_cast<double*>(Y->x);
    std::size_t pos = 0;
    for (int k = 0; k <= N; ++k) {
      const Node& g = nodes[k];
      schurBlocks(k, Ykk, Ynext);
      for (int a = 0; a < g.m; ++a) {
        for (int b = a; b < g.m; ++b) x[pos++] = Ykk(b, a);
        if (k < N && a >= g.m - nx)
          for (int b = 0; b < nodes[k + 1].m; ++b) x[pos++] = Ynext(b, a - (g.m - nx));
      }
    }
    cholmod_factorize(Y, L, &cc);
    return cc.status == CHOLMOD_OK;
  }

  /// Y^-1 applied to the stacked right-hand side (one block per node) -> multipliers.
  bool solveWithSchur(std::vector<VecX>& rhs, VecX& multipliers) {
    multipliers.resize(nu.size());
    if (block_factorization) {
      block_factor.solveInPlace(rhs);
      for (int k = 0; k <= N; ++k) multipliers.segment(nodes[k].offset, nodes[k].m) = rhs[k];
    } else {
      auto* bx = static_cast<double*>(B->x);
      for (int k = 0; k <= N; ++k) Eigen::Map<VecX>(bx + nodes[k].offset, nodes[k].m) = rhs[k];
      if (!cholmod_solve2(CHOLMOD_A, L, B, nullptr, &Xsol, nullptr, &Ywork, &Ework, &cc)) return false;
      multipliers = Eigen::Map<VecX>(static_cast<double*>(Xsol->x), static_cast<Eigen::Index>(nu.size()));
    }
    return multipliers.allFinite();
  }

  /// Largest entries of a condensed KKT residual: its stationarity and constraint rows.
  struct KktResidual {
    double stationarity = 0.0, constraints = 0.0;
  };
  /// The condensed KKT system's residual per node (g: stationarity, r: constraint rows) at
  /// the step dz (null: the step zero, the linearisation point) with multipliers y.
  KktResidual condensedResidual(const OcpEvaluation& e, const std::vector<VecX>* dz, const VecX& y,
                                std::vector<VecX>& g, std::vector<VecX>& r) const {
    KktResidual worst;
    for (int k = 0; k <= N; ++k) {
      const Node& n = nodes[k];
      g[k] = n.gp;
      g[k].noalias() += n.Ap.transpose() * y.segment(n.offset, n.m);
      if (k > 0) {
        const Node& p = nodes[k - 1];
        g[k].tail(nx).noalias() +=
            e.nodes[k - 1].defect_next.transpose() * y.segment(p.offset + p.m - nx, nx);
      }
      r[k] = n.rp;
      if (dz) {
        g[k].noalias() += n.Hp * (*dz)[k];
        r[k].noalias() += n.Ap * (*dz)[k];
        if (k < N) r[k].tail(nx).noalias() += e.nodes[k].defect_next * (*dz)[k + 1].tail(nx);
      }
      worst.stationarity = std::max(worst.stationarity, g[k].cwiseAbs().maxCoeff());
      if (r[k].size()) worst.constraints = std::max(worst.constraints, r[k].cwiseAbs().maxCoeff());
    }
    return worst;
  }

  /// Fills Y's values, factorises (unless it is factorised already) and solves for the
  /// new equality multipliers.
  bool solveSchur(const OcpEvaluation& e, bool factorize = true) {
    if (factorize && !factorizeSchur()) return false;
    // Everything below is in the reordered variables (u, x) of each node.
    std::vector<VecX>& g = kkt_g;
    std::vector<VecX>& r = kkt_r;
    g.resize(N + 1);
    r.resize(N + 1);
    for (int k = 0; k <= N; ++k) {
      g[k] = nodes[k].gp;
      r[k] = nodes[k].rp;
    }
    step.resize(N + 1);
    if (!backsolve(g, r, step, nu_new)) return false;
    if (!refine(e, g, r)) return false;
    finishStep();
    return true;
  }

  /// The kept linearisation solved again after its gradient moved by delta_g (reordered,
  /// per node): the system is linear, so the new step is the kept one plus the solution
  /// for delta_g alone. That solution is small, so the kept step's accuracy carries over
  /// and refinement rarely needs a round (a solve from scratch needs one in most steps).
  bool resolveSchur(const OcpEvaluation& e, const std::vector<VecX>& delta_g) {
    std::vector<VecX>& zero = kkt_r;  // free until refine() below takes it as scratch
    std::vector<VecX>& ddz = delta_step;
    zero.resize(N + 1);
    ddz.resize(N + 1);
    for (int k = 0; k <= N; ++k) zero[k].setZero(nodes[k].rp.size());
    VecX& dnu = delta_nu;
    if (!backsolve(delta_g, zero, ddz, dnu)) return false;
    for (int k = 0; k <= N; ++k) step[k] += ddz[k];
    nu_new += dnu;
    std::vector<VecX>& g = kkt_g;  // scratch for refine()
    std::vector<VecX>& r = kkt_r;
    g.resize(N + 1);
    if (!refine(e, g, r, &delta_g)) return false;
    finishStep();
    return true;
  }

  /// Refines (step, nu_new) on the condensed system of the nodes' gp and rp: the barrier
  /// terms make Y ill-conditioned, and the linearised constraints must hold to the
  /// tolerance after a full step; near convergence the line search needs the direction to
  /// 1e-13 relative to the data. A real-time step has no line search: it stops once the
  /// solve's stationarity and constraint residuals are each below rti_solve_tolerance times
  /// their own at the linearisation point (an inexact Newton step whose error vanishes with
  /// them, so repeated steps settle where refined ones do, and feasibility is not traded
  /// for the consensus gradient; the consensus penalty would otherwise ask a round in most
  /// steps). A re-solve passes the gradient's change: the residual at the linearisation
  /// point is the kept one moved by it (the multipliers there are the same), which saves a
  /// pass over the nodes. g and r are scratch.
  bool refine(const OcpEvaluation& e, std::vector<VecX>& g, std::vector<VecX>& r,
              const std::vector<VecX>* delta_g = nullptr) {
    double scale = 1.0;
    for (int k = 0; k <= N; ++k)
      scale = std::max({scale, nodes[k].gp.cwiseAbs().maxCoeff(),
                        nodes[k].rp.size() ? nodes[k].rp.cwiseAbs().maxCoeff() : 0.0});
    double tolerance_g = kRefinementTolerance * scale, tolerance_r = tolerance_g;
    if (forcing_tolerance > 0.0) {
      KktResidual start;
      if (delta_g && static_cast<int>(start_residual.size()) == N + 1) {
        start.constraints = start_constraints;
        for (int k = 0; k <= N; ++k) {
          start_residual[k] += (*delta_g)[k];
          start.stationarity = std::max(start.stationarity, start_residual[k].cwiseAbs().maxCoeff());
        }
      } else {
        start = condensedResidual(e, nullptr, nu, g, r);
        start_residual = g;
        start_constraints = start.constraints;
      }
      tolerance_g = std::max(tolerance_g, forcing_tolerance * start.stationarity);
      tolerance_r = std::max(tolerance_r, forcing_tolerance * start.constraints);
    }
    VecX& dnu = delta_nu;
    std::vector<VecX>& ddz = delta_step;
    ddz.resize(N + 1);
    for (int round = 0; round < 3; ++round) {
      const KktResidual worst = condensedResidual(e, &step, nu_new, g, r);
      if (worst.stationarity <= tolerance_g && worst.constraints <= tolerance_r) break;
      if (!backsolve(g, r, ddz, dnu)) return false;
      for (int k = 0; k <= N; ++k) step[k] += ddz[k];
      nu_new += dnu;
    }
    return true;
  }

  /// The nodes' steps in their own variable order, the fixed variables' steps and the
  /// fixed rows' multipliers, from the reordered step.
  void finishStep() {
    for (int k = 0; k <= N; ++k) {
      Node& n = nodes[k];
      n.dz.resize(n.nz);
      n.dz(n.permutation()) = step[k];
      for (std::size_t j = 0; j < n.fixed.size(); ++j) n.dz[n.fixed[j].var] = n.fixed_step[j];
      // A fixed row's multiplier from its variable's stationarity (the row's only entry).
      n.nu_fixed_new.resize(n.fixed_step.size());
      for (std::size_t j = 0; j < n.fixed.size(); ++j) {
        const FixedVariable& f = n.fixed[j];
        const double dual =
            n.Ht.row(f.var).dot(n.dz) + n.gt[f.var] + n.A.col(f.var).dot(nu_new.segment(n.offset, n.m));
        n.nu_fixed_new[j] = -dual / f.coefficient;
      }
    }
  }

  /// One solve of the condensed KKT system with gradient g and equality residuals r,
  /// using the node factors and the factorised Y. With Hp = L L^T and w = L^-1 g, the
  /// terms A Hp^-1 g are V^T w (and Ux^T w_x for the previous node's dynamics rows, as
  /// L^-T keeps the state block apart), and dz = -L^-T (w + V nu + [0; Ux nu_prev]): one
  /// triangular solve each way per node instead of two full solves.
  bool backsolve(const std::vector<VecX>& g, const std::vector<VecX>& r, std::vector<VecX>& dz,
                 VecX& multipliers) {
    w_scratch.resize(N + 1);
    for (int k = 0; k <= N; ++k) {
      w_scratch[k] = g[k];
      nodes[k].solveL(w_scratch[k]);
    }
    block_rhs.resize(N + 1);
    for (int k = 0; k <= N; ++k) {
      const Node& n = nodes[k];
      block_rhs[k] = r[k];
      block_rhs[k].noalias() -= n.V.transpose() * w_scratch[k];
      if (k < N) block_rhs[k].tail(nx).noalias() -= nodes[k + 1].Ux.transpose() * w_scratch[k + 1].tail(nx);
    }
    if (!solveWithSchur(block_rhs, multipliers)) return false;
    for (int k = 0; k <= N; ++k) {
      const Node& n = nodes[k];
      VecX& t = w_scratch[k];
      t.noalias() += n.V * multipliers.segment(n.offset, n.m);
      if (k > 0) {
        const Node& p = nodes[k - 1];
        t.tail(nx).noalias() += n.Ux * multipliers.segment(p.offset + p.m - nx, nx);
      }
      n.solveLt(t);
      dz[k] = -t;
    }
    return true;
  }

  /// Slack and dual steps from the primal step; the largest steps that keep them interior.
  void slackSteps(const OcpEvaluation& e, double& alpha_primal, double& alpha_dual) {
    const double tau = std::max(0.99, 1.0 - mu);
    alpha_primal = alpha_dual = 1.0;
    for (int k = 0; k <= N; ++k) {
      Node& n = nodes[k];
      const NodeEvaluation& ne = e.nodes[k];
      const int m = static_cast<int>(n.in.size());
      n.ds.resize(m);
      n.dzl.setZero(m);
      n.dzu.setZero(m);
      for (int j = 0; j < m; ++j) {
        const int i = n.in[j];
        double row_dz = 0.0;  // ne.c_z.row(i).dot(n.dz) over the row's nonzeros
        for (int p = n.in_start[j]; p < n.in_start[j + 1]; ++p)
          row_dz += ne.c_z(i, n.in_cols[p]) * n.dz[n.in_cols[p]];
        n.ds[j] = row_dz + ne.c[i] - n.s[j];
        if (std::isfinite(ne.lower[i])) {
          const double tl = n.s[j] - ne.lower[i];
          n.dzl[j] = mu / tl - n.zl[j] - n.zl[j] / tl * n.ds[j];
          if (n.ds[j] < 0) alpha_primal = std::min(alpha_primal, -tau * tl / n.ds[j]);
          if (n.dzl[j] < 0) alpha_dual = std::min(alpha_dual, -tau * n.zl[j] / n.dzl[j]);
        }
        if (std::isfinite(ne.upper[i])) {
          const double tu = ne.upper[i] - n.s[j];
          n.dzu[j] = mu / tu - n.zu[j] + n.zu[j] / tu * n.ds[j];
          if (n.ds[j] > 0) alpha_primal = std::min(alpha_primal, tau * tu / n.ds[j]);
          if (n.dzu[j] < 0) alpha_dual = std::min(alpha_dual, -tau * n.zu[j] / n.dzu[j]);
        }
      }
    }
  }

  /// Infeasibility theta (l1 norm of all equality residuals, slack equations included)
  /// and the barrier objective phi, at slacks s + alpha ds: the two filter measures.
  void measures(const OcpEvaluation& e, double alpha, double& theta, double& phi) const {
    phi = e.cost;
    theta = e.initial_defect.lpNorm<1>();
    for (int k = 0; k <= N; ++k) {
      const Node& n = nodes[k];
      const NodeEvaluation& ne = e.nodes[k];
      if (ne.defect.size()) theta += ne.defect.lpNorm<1>();
      for (int i : n.eq) theta += std::abs(ne.c[i] - ne.lower[i]);
      for (std::size_t j = 0; j < n.in.size(); ++j) {
        const int i = n.in[j];
        const double s = n.s[j] + alpha * n.ds[j];
        theta += std::abs(ne.c[i] - s);
        if (std::isfinite(ne.lower[i])) phi -= mu * std::log(s - ne.lower[i]);
        if (std::isfinite(ne.upper[i])) phi -= mu * std::log(ne.upper[i] - s);
      }
    }
  }

  /// Directional derivative of the barrier objective along the step.
  double barrierSlope(const OcpEvaluation& e) const {
    double d = 0.0;
    for (int k = 0; k <= N; ++k) {
      const Node& n = nodes[k];
      const NodeEvaluation& ne = e.nodes[k];
      d += ne.gradient.dot(n.dz);
      for (std::size_t j = 0; j < n.in.size(); ++j) {
        const int i = n.in[j];
        if (std::isfinite(ne.lower[i])) d -= mu * n.ds[j] / (n.s[j] - ne.lower[i]);
        if (std::isfinite(ne.upper[i])) d += mu * n.ds[j] / (ne.upper[i] - n.s[j]);
      }
    }
    return d;
  }

  /// Interior-point iterations on the QP of linearisation e. On entry the nodes hold the
  /// first step (dz, ds, dzl, dzu) and its step lengths; on exit dz is the accumulated QP
  /// step and slacks and multipliers are those of the QP iterate.
  void solveQp(const OcpEvaluation& e, std::vector<VecX>& dz_total, double& alpha_p, double& alpha_d,
               int iterations, double regularization) {
    OcpEvaluation& lin = qp;
    lin = e;
    for (int k = 0; k <= N; ++k) dz_total[k] = VecX::Zero(nodes[k].nz);
    for (int inner = 0;; ++inner) {
      for (int k = 0; k <= N; ++k) dz_total[k] += alpha_p * nodes[k].dz;
      acceptSlacks(alpha_p, alpha_d);
      if (inner + 1 >= iterations) break;
      // The linear model at the accumulated step.
      for (int k = 0; k <= N; ++k) {
        const NodeEvaluation& ne = e.nodes[k];
        NodeEvaluation& nl = lin.nodes[k];
        nl.gradient = ne.gradient + ne.hessian * dz_total[k];
        if (ne.c.size()) nl.c = ne.c + ne.c_z * dz_total[k];
        if (k < N)
          nl.defect = ne.defect + ne.defect_z * dz_total[k] + ne.defect_next * dz_total[k + 1].head(nx);
      }
      lin.initial_defect = e.initial_defect + e.initial_defect_z * dz_total[0].head(nx);
      for (int k = 0; k <= N; ++k) assembleEqualities(k, lin);
      if (!condense(lin, regularization) || !solveSchur(lin)) break;  // keep what we have
      slackSteps(lin, alpha_p, alpha_d);
      double step = 0.0;
      for (int k = 0; k <= N; ++k) step = std::max(step, nodes[k].dz.cwiseAbs().maxCoeff());
      if (alpha_p * step < 1e-9) break;
    }
  }

  void acceptSlacks(double alpha_primal, double alpha_dual) {
    for (auto& n : nodes) {
      n.nu_fixed += alpha_primal * (n.nu_fixed_new - n.nu_fixed);
      n.s += alpha_primal * n.ds;
      n.zl += alpha_dual * n.dzl;
      n.zu += alpha_dual * n.dzu;
    }
    nu += alpha_primal * (nu_new - nu);
  }
};

SqpSolver::SqpSolver() : impl_(std::make_unique<Impl>()) {}
SqpSolver::~SqpSolver() = default;

void SqpSolver::setOptions(const SolverOptions& options) {
  SqpSettings s = settings_;
  for (const auto& [key, value] : options) {
    auto positive = [&](double x) {
      if (!(x > 0.0)) throw SolverError("sqp option '" + key + "': expected a positive number");
      return x;
    };
    if (key == "tolerance_violation")
      s.tolerance_violation = positive(optionAs<double>(key, value));
    else if (key == "tolerance_stationarity")
      s.tolerance_stationarity = positive(optionAs<double>(key, value));
    else if (key == "tolerance_complementarity")
      s.tolerance_complementarity = positive(optionAs<double>(key, value));
    else if (key == "max_iterations") {
      s.max_iterations = optionAs<long>(key, value);
      if (s.max_iterations < 1) throw SolverError("sqp option 'max_iterations': expected an integer >= 1");
    } else if (key == "mu_initial")
      s.mu_initial = positive(optionAs<double>(key, value));
    else if (key == "mu_min")
      s.mu_min = positive(optionAs<double>(key, value));
    else if (key == "mu_rti")
      s.mu_rti = positive(optionAs<double>(key, value));
    else if (key == "regularization")
      s.regularization = positive(optionAs<double>(key, value));
    else if (key == "line_search")
      s.line_search = optionAs<bool>(key, value);
    else if (key == "rti_line_search")
      s.rti_line_search = optionAs<bool>(key, value);
    else if (key == "rti_solve_tolerance")
      s.rti_solve_tolerance = positive(optionAs<double>(key, value));
    else if (key == "rti_qp_iterations") {
      s.rti_qp_iterations = optionAs<long>(key, value);
      if (s.rti_qp_iterations < 1)
        throw SolverError("sqp option 'rti_qp_iterations': expected an integer >= 1");
    } else if (key == "schur_factorization") {
      const auto name = optionAs<std::string>(key, value);
      if (name == "cholmod")
        s.schur_factorization = SchurFactorization::Cholmod;
      else if (name == "block_tridiagonal")
        s.schur_factorization = SchurFactorization::BlockTridiagonal;
      else
        throw SolverError(
            "sqp option 'schur_factorization': expected \"cholmod\" or \"block_tridiagonal\", got \"" + name +
            "\"");
    } else if (key == "print_level")
      s.print_level = optionAs<long>(key, value);
    else
      throw SolverError("sqp: unknown option '" + key +
                        "' (known: tolerance_violation, tolerance_stationarity, tolerance_complementarity, "
                        "max_iterations, mu_initial, mu_min, mu_rti, regularization, line_search, "
                        "rti_line_search, rti_qp_iterations, rti_solve_tolerance, schur_factorization, "
                        "print_level)");
  }
  settings_ = s;
}

void SqpSolver::setup(OcpProblem& problem) {
  impl_ = std::make_unique<Impl>();
  impl_->ocp = &problem;
  impl_->N = problem.horizon();
  impl_->nx = problem.nx();
  impl_->nodes.assign(problem.horizon() + 1, Impl::Node());
  impl_->mu = settings_.mu_initial;
}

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
  Impl& m = *impl_;
  m.last_rti.valid = false;  // its nodes moved
  // Slacks, bound duals and equality multipliers move with their nodes; the last control
  // node repeats like the trajectory does, and node N (state only) keeps its own. Where a
  // node's rows change with the new references, partition() starts its slacks afresh.
  for (int shift = 0; shift < nodes && m.N >= 2; ++shift) {
    // Multipliers: each node's from the next one's, where the sizes agree (node 0 also
    // carries the initial-state rows: its multipliers keep their size), read from a copy.
    m.nu_before_shift = m.nu;
    for (int k = 0; k + 1 < m.N; ++k) {
      const Impl::Node &to = m.nodes[k], &from = m.nodes[k + 1];
      if (from.m == to.m) m.nu.segment(to.offset, to.m) = m.nu_before_shift.segment(from.offset, from.m);
    }
    // The rest moves down by swaps (a copy between nodes of different sizes would
    // reallocate), which leaves node 0's old data at node N - 1; that node repeats instead.
    for (int k = 0; k + 1 < m.N; ++k) {
      auto to = m.nodes[k].warmStart(), from = m.nodes[k + 1].warmStart();
      to.swap(from);  // swaps what the references refer to
    }
    m.nodes[m.N - 1].warmStart() = m.nodes[m.N - 2].warmStart();
  }
}

bool SqpSolver::dynamicsMultipliers(std::vector<VecX>& nu) const {
  const Impl& m = *impl_;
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

SolverStatus SqpSolver::resolveStep(OcpTrajectory& w) {
  if (!impl_->ocp) return SolverStatus::NotSetUp;
  Impl& m = *impl_;
  if (!m.last_rti.valid) return rtiStep(w);
  m.last_rti.valid = false;  // again below once the step is taken
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<VecX>& delta_gp = m.delta_gp;
  m.restoreLinearisation(delta_gp);
  if (!m.resolveSchur(m.ev, delta_gp)) return SolverStatus::LinearSolveFailed;
  double alpha_p = 1.0, alpha_d = 1.0;
  m.slackSteps(m.ev, alpha_p, alpha_d);
  std::vector<VecX>& dz = m.step_out;
  dz.resize(m.N + 1);
  for (int k = 0; k <= m.N; ++k) dz[k] = m.nodes[k].dz;
  w = m.last_rti.point;
  takeStep(w, dz, alpha_p, alpha_p, alpha_d, false);
  m.last_rti.valid = true;
  // The statistics stay those of the linearisation point, as after the step it repeats.
  stats_.total_seconds = seconds(t_start);
  return SolverStatus::StepTaken;
}

SolverStatus SqpSolver::solve(OcpTrajectory& w) {
  return iterate(w, static_cast<int>(settings_.max_iterations), settings_.line_search, false);
}

SolverStatus SqpSolver::iterate(OcpTrajectory& w, int max_iterations, bool line_search, bool rti) {
  {  // fresh statistics in the histories' storage: a real-time step allocates nothing once warm
    SolverStatistics fresh;
    fresh.iteration_seconds.swap(stats_.iteration_seconds);
    fresh.cost_history.swap(stats_.cost_history);
    fresh.violation_history.swap(stats_.violation_history);
    fresh.stationarity_history.swap(stats_.stationarity_history);
    for (auto* history : {&fresh.iteration_seconds, &fresh.cost_history, &fresh.violation_history,
                          &fresh.stationarity_history})
      history->clear();
    stats_ = std::move(fresh);
  }
  if (!impl_->ocp) return SolverStatus::NotSetUp;
  limitLibraryThreads();  // OpenMP's dynamic mode is per calling thread
  Impl& m = *impl_;
  OcpProblem& ocp = *m.ocp;
  m.block_factorization = settings_.schur_factorization == SchurFactorization::BlockTridiagonal;
  m.forcing_tolerance = rti && !settings_.rti_line_search ? settings_.rti_solve_tolerance : 0.0;
  const auto t_start = std::chrono::steady_clock::now();
  SolverStatus status = SolverStatus::MaxIterations;
  std::vector<VecX>& dz = m.step_out;
  dz.resize(m.N + 1);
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
    ocp.evaluate(w, m.ev);
    if (!m.ev.ok()) {
      status = SolverStatus::NumericalError;
      break;
    }
    m.partition(m.ev);
    m.warm = true;
    for (int k = 0; k <= m.N; ++k) m.assembleEqualities(k, m.ev);
    stats_.cost = m.ev.cost;
    stats_.violation = m.ev.violation();
    // A real-time iteration tests no convergence: it skips these two passes over the nodes
    // (-1: not computed) unless it prints them.
    const bool measure_optimality = !rti || settings_.print_level > 0;
    stats_.stationarity = measure_optimality ? m.stationarity(m.ev) : -1.0;
    stats_.complementarity = measure_optimality ? m.complementarity(m.ev) : -1.0;
    stats_.cost_history.push_back(stats_.cost);
    stats_.violation_history.push_back(stats_.violation);
    stats_.stationarity_history.push_back(stats_.stationarity);
    if (settings_.print_level > 0)
      std::printf("sqp %3d  cost %.6e  viol %.2e  stat %.2e  compl %.2e  mu %.1e\n", it, stats_.cost,
                  stats_.violation, stats_.stationarity, stats_.complementarity, m.mu);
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

    if (!m.condense(m.ev, settings_.regularization)) {
      if (settings_.print_level > 0) std::printf("sqp: a node Hessian is not positive definite\n");
      status = SolverStatus::LinearSolveFailed;
      break;
    }
    if (!m.solveSchur(m.ev)) {
      if (settings_.print_level > 0) std::printf("sqp: the Schur complement is not positive definite\n");
      status = SolverStatus::LinearSolveFailed;
      break;
    }
    if (settings_.print_level > 2) {
      double lin = 0.0;  // linearised equality residual after the step: accuracy of the solve
      int worst_k = -1;
      for (int k = 0; k <= m.N; ++k) {
        VecX res = m.nodes[k].r + m.nodes[k].A * m.nodes[k].dz;
        if (k < m.N) res.tail(m.nx) += m.ev.nodes[k].defect_next * m.nodes[k + 1].dz.head(m.nx);
        if (res.size() && res.cwiseAbs().maxCoeff() > lin) {
          lin = res.cwiseAbs().maxCoeff();
          worst_k = k;
        }
      }
      std::printf("      linearised residual %.3e at node %d\n", lin, worst_k);
      // worst violated path constraint
      double worst = 0.0;
      int wk = -1, wi = -1;
      for (int k = 0; k <= m.N; ++k) {
        const auto& ne = m.ev.nodes[k];
        for (int i = 0; i < ne.c.size(); ++i) {
          const double v = std::max(ne.lower[i] - ne.c[i], ne.c[i] - ne.upper[i]);
          if (v > worst) {
            worst = v;
            wk = k;
            wi = i;
          }
        }
        if (ne.defect.size() && ne.defect.cwiseAbs().maxCoeff() > worst) {
          worst = ne.defect.cwiseAbs().maxCoeff();
          wk = k;
          wi = -2;
        }
      }
      std::printf("      worst violation %.3e at node %d row %d\n", worst, wk, wi);
    }
    double alpha_p = 1.0, alpha_d = 1.0;
    m.slackSteps(m.ev, alpha_p, alpha_d);
    for (int k = 0; k <= m.N; ++k) dz[k] = m.nodes[k].dz;

    double alpha = alpha_p;
    if (rti && settings_.rti_qp_iterations > 1) {
      // Solve the QP of this linearisation further before moving: more interior-point
      // iterations on the linear model (cost gradient g + H dz, constraints c + C dz,
      // defects d + D dz), then one full step. One IP iteration alone is cut short by the
      // fraction to the boundary whenever the active set changes (a contact switch, a
      // push), and the plan would lag the robot.
      m.solveQp(m.ev, dz, alpha_p, alpha_d, static_cast<int>(settings_.rti_qp_iterations),
                settings_.regularization);
      ocp.retract(w, dz, 1.0);
      if (settings_.print_level > 1)
        std::printf("      QP: last alpha primal %.3e dual %.3e\n", alpha_p, alpha_d);
    } else {
      if (rti && !line_search) m.keepLinearisation(w);
      if (!takeStep(w, dz, alpha, alpha_p, alpha_d, line_search)) {
        status = SolverStatus::LineSearchFailed;
        break;
      }
    }
    stats_.iterations = it + 1;
    stats_.iteration_seconds.push_back(seconds(t_it));
  }
  stats_.total_seconds = seconds(t_start);
  return status;
}

bool SqpSolver::takeStep(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha, double alpha_p,
                         double alpha_d, bool line_search) {
  Impl& m = *impl_;
  OcpProblem& ocp = *m.ocp;
  // Filter line search, or (real-time iterations) the step cut to the fraction to the
  // boundary only; then the slacks and their duals follow.
  if (line_search) {
    // Filter-type acceptance (after Waechter and Biegler): a trial point must reduce the
    // infeasibility or the barrier objective; near feasibility, where the step is a
    // descent direction, the barrier objective must satisfy Armijo. Unlike an l1 merit
    // with large multipliers, this accepts full Gauss-Newton steps near the solution.
    double theta0, phi0;
    m.measures(m.ev, 0.0, theta0, phi0);
    if (m.theta_max < 0) m.theta_max = 1e4 * std::max(1.0, theta0);
    const double theta_min = 1e-4 * std::max(1.0, m.theta_max * 1e-4);
    const double slope = m.barrierSlope(m.ev);
    if (settings_.print_level > 1) std::printf("      theta %.3e phi %.6e slope %.3e\n", theta0, phi0, slope);
    bool accepted = false;
    for (int ls = 0; ls < 25; ++ls) {
      OcpTrajectory trial = w;
      ocp.retract(trial, dz, alpha);
      ocp.evaluate(trial, m.trial);
      if (m.trial.ok()) {
        double theta, phi;
        m.measures(m.trial, alpha, theta, phi);
        const bool f_type = theta0 <= theta_min && slope < 0;
        // Armijo up to phi's round-off: near a solution the predicted decrease can be below
        // it (slope -8e-9 at phi 1.2e4), and every alpha would fail (the line search then
        // shrank alpha to 1e-7 and failed: a front/back study start, seed 7).
        const bool ok =
            f_type ? phi <= phi0 + 1e-4 * alpha * slope + 10.0 * kEpsilon * std::abs(phi0)
                   : theta <= m.theta_max && (theta <= (1 - 1e-5) * theta0 || phi <= phi0 - 1e-5 * theta0);
        if (ok) {
          w = std::move(trial);
          accepted = true;
          break;
        }
      }
      alpha *= 0.5;
    }
    if (!accepted) return false;
  } else {
    ocp.retract(w, dz, alpha);
  }
  if (settings_.print_level > 1)
    std::printf("      alpha primal %.3e (max %.3e) dual %.3e\n", alpha, alpha_p, alpha_d);
  m.acceptSlacks(alpha, alpha_d);
  return true;
}

}  // namespace dwmpc::sqp
