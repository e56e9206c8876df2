#pragma once
// The sqp backend's state, kept between calls (the warm start) and reused within a step
// (so that a real-time step allocates nothing once warm, contact switches included: the
// sizes that change with the contacts are Kept at the largest seen): per node, the partition of its
// rows, the interior-point slacks and duals, the condensed KKT block and its factor; for
// the horizon, the equality multipliers, the Schur complement's factor and the scratch.
// The files beside this one each fill a part of it: interior_point (rows, slacks,
// duals), condensed_kkt (the linear solve), filter_line_search, rti_linearisation.

#include <Eigen/Cholesky>
#include <dwmpc/solver/stage_nlp.hpp>
#include <dwmpc/solver/subsystem_solver.hpp>  // DiagnosticSink
#include <memory>
#include <tuple>
#include <vector>

#include "schur_factor.hpp"
#include "step_profile.hpp"

namespace dwmpc::sqp {

/// An equality row on one control variable alone (a swing foot's force component held at
/// zero): the variable is eliminated from the node's KKT block instead of carried with a
/// row of its own, which shrinks both the node factor and the Schur complement.
struct FixedVariable {
  int row = 0, var = 0;  // constraint row, variable of the node
  double coefficient = 1.0;
  bool operator==(const FixedVariable& o) const { return row == o.row && var == o.var; }
};

struct NodeWorkspace {
  std::vector<int> eq, in;  // path-constraint rows: equalities, inequalities
  // The nonzero columns of each inequality row at the last condense(), inequality j's in
  // in_cols[in_start[j] .. in_start[j + 1]): the rows are sparse (bounds, friction, one
  // leg's velocity), and the slack steps need only these entries.
  std::vector<int> in_start, in_cols;
  std::vector<FixedVariable> fixed;               // the equalities that fix a control variable
  std::vector<int> kept;                          // the other equalities: rows of A
  KeptVector fixed_step, nu_fixed, nu_fixed_new;  // the fixed variables' steps, their rows' multipliers
  KeptVector s, zl, zu;                           // slacks of the inequalities and their bound duals
  KeptVector ds, dzl, dzu;
  /// The warm start that shiftWarmStart() moves from node to node (the multipliers of the
  /// equality rows apart: they live in one vector).
  auto warmStart() { return std::tie(eq, in, fixed, nu_fixed, s, zl, zu); }
  KeptMatrix Ht, A;  // condensed Hessian and equality Jacobian on this node
  // The same with the variables reordered as (u, x), so that the previous node's
  // dynamics rows touch only the last block: their Schur factor is then L_xx^-1 D^T.
  std::vector<int> perm;  // permuted position -> original variable
  /// perm as Eigen indices: an indexed view over a std::vector copies it to the heap,
  /// over a Map it does not.
  Eigen::Map<const Eigen::ArrayXi> permutation() const {
    return Eigen::Map<const Eigen::ArrayXi>(perm.data(), static_cast<Eigen::Index>(perm.size()));
  }
  KeptMatrix Hp, Ap, V, Ux;  // P Ht P^T, A P^T, V = L^-1 Ap^T, Ux = L_xx^-1 D_{k-1}^T
  // Hp = L L^T, L in the lower triangle. The cost couples no control with a state (and
  // the inequality rows touch one or the other), so Hp is usually block diagonal in
  // (u, x): then L is too, and each block is factorised and solved apart.
  KeptMatrix L;
  int free = 0;        // controls left in the factor: the (u) block's size
  bool split = false;  // Hp has no (x, u) entries
  // Empty blocks are skipped: Eigen's kernels bind references to their null data.
  template <typename M>
  void solveL(M&& x) const {  // x <- L^-1 x
    if (x.size() == 0) return;
    if (split) {
      const int s = static_cast<int>(L.rows()) - free;
      if (free > 0) L.topLeftCorner(free, free).triangularView<Eigen::Lower>().solveInPlace(x.topRows(free));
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
        L.topLeftCorner(free, free).triangularView<Eigen::Lower>().transpose().solveInPlace(x.topRows(free));
      if (s > 0)
        L.bottomRightCorner(s, s).triangularView<Eigen::Lower>().transpose().solveInPlace(x.bottomRows(s));
    } else {
      L.triangularView<Eigen::Lower>().transpose().solveInPlace(x);
    }
  }
  KeptVector gp, rp;  // gradient and equality residuals with the fixed steps taken
  KeptVector gt, dz, r;
  int m = 0, offset = 0;  // equality rows of this group (kept) and their offset
  int nz = 0;             // variables of the node; perm.size() of them stay in the factor
};

/// The last real-time step's linearisation point and the warm start it was taken with,
/// for resolveStep: the nodes still hold that step's factors.
struct Linearisation {
  bool valid = false;
  OcpTrajectory point;
  std::vector<KeptVector> s, zl, zu, nu_fixed;  // per node
  KeptVector nu;
};

struct SqpWorkspace {
  StageNlp* ocp = nullptr;
  DiagnosticSink diagnostics;  // empty: stdout
  int N = 0, nx = 0;
  std::vector<NodeWorkspace> nodes;
  OcpEvaluation ev, trial, qp;
  KeptVector nu, nu_new;  // equality multipliers, stacked over the nodes
  bool warm = false;
  double mu = 0.1;
  double theta_max = -1.0;  // filter's upper bound on infeasibility, set at the first step

  int dynRows(int k) const { return k < N ? nx : 0; }
  int initRows(int k) const { return k == 0 ? nx : 0; }

  // The condensed KKT solve (condensed_kkt.cpp).
  std::unique_ptr<SchurFactor> schur;  // made for the chosen SchurFactorization
  SchurFactorization schur_kind = SchurFactorization::Cholmod;
  double dual_regularization = 1e-13;  // keeps Y definite when constraints are nearly dependent
  static constexpr double kRefinementTolerance =
      1e-13;                               // KKT residual after refinement, relative to the data
  double forcing_tolerance = 0.0;          // > 0: or relative to the KKT residual at the start
  std::vector<KeptVector> step;            // the last solve's step per node, reordered as (u, x)
  std::vector<KeptVector> start_residual;  // its stationarity rows at the step zero, per node
  double start_constraints = 0.0;          // and its largest constraint residual there

  Linearisation last_rti;
  StepProfile profile;  // of the last step

  // Scratch, kept so that a real-time step allocates nothing once warm.
  std::vector<int> is_fixed;                // per variable of a node
  std::vector<FixedVariable> fixed_before;  // a node's fixed variables before partition()
  std::vector<int> eq_scratch, in_scratch;
  // Per node, in the reordered variables: their count changes with the fixed variables.
  std::vector<KeptVector> kkt_g, kkt_r, delta_step, delta_gp, block_rhs;
  std::vector<KeptVector> w_scratch;  // backsolve: L^-1 g per node
  std::vector<VecX> step_out;         // per node, in its own variables
  KeptVector delta_nu, nu_before_shift;
};

}  // namespace dwmpc::sqp
