#include "condensed_kkt.hpp"

#include <algorithm>
#include <cmath>

namespace dwmpc::sqp {

namespace {

using Clock = std::chrono::steady_clock;

/// Hp = L L^T in place in n.L, block by block when the controls and the state decouple.
bool factorNode(NodeWorkspace& n, int nx) {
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

/// Y's blocks from the node factors: diagonal V^T V (+ Ux^T Ux of the next node on the
/// dynamics rows), below the diagonal V_x^T Ux (rows of group k+1, columns of group k's
/// dynamics rows). Both factorisations read the diagonal block's lower triangle only, so
/// only that is formed (a symmetric rank update: a third fewer operations than the
/// product at these sizes).
class NodeSchurBlocks final : public SchurBlocks {
 public:
  explicit NodeSchurBlocks(const SqpWorkspace& ws) : ws_(ws) {}
  int count() const override { return ws_.N + 1; }
  int size(int k) const override { return ws_.nodes[k].m; }
  int coupling() const override { return ws_.nx; }
  void fill(int k, KeptMatrix& diagonal, KeptMatrix& below) const override {
    const NodeWorkspace& g = ws_.nodes[k];
    const int nx = ws_.nx;
    diagonal.setZero(g.m, g.m);
    if (g.V.size()) diagonal.selfadjointView<Eigen::Lower>().rankUpdate(g.V.transpose());
    if (k < ws_.N) {
      const NodeWorkspace& h = ws_.nodes[k + 1];
      if (h.Ux.size())
        diagonal.bottomRightCorner(nx, nx).selfadjointView<Eigen::Lower>().rankUpdate(h.Ux.transpose());
      below.noalias() = h.V.bottomRows(nx).transpose() * h.Ux;
    }
    diagonal.diagonal().array() += ws_.dual_regularization;
  }

 private:
  const SqpWorkspace& ws_;
};

/// Largest entries of a condensed KKT residual: its stationarity and constraint rows.
struct KktResidual {
  double stationarity = 0.0, constraints = 0.0;
};

/// The condensed KKT system's residual per node (g: stationarity, r: constraint rows) at
/// the step dz (null: the step zero, the linearisation point) with multipliers y.
KktResidual condensedResidual(SqpWorkspace& ws, const OcpEvaluation& e, const std::vector<KeptVector>* dz,
                              const KeptVector& y, std::vector<KeptVector>& g, std::vector<KeptVector>& r) {
  const int N = ws.N, nx = ws.nx;
  KktResidual worst;
  ++(dz ? ws.profile.residual_passes : ws.profile.start_residual_passes);
  for (int k = 0; k <= N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
    g[k] = n.gp;
    g[k].noalias() += n.Ap.transpose() * y.segment(n.offset, n.m);
    if (k > 0) {
      const NodeWorkspace& p = ws.nodes[k - 1];
      g[k].tail(nx).noalias() += e.nodes[k - 1].defect_next.transpose() * y.segment(p.offset + p.m - nx, nx);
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

/// One solve of the condensed KKT system with gradient g and equality residuals r, using
/// the node factors and the factorised Y. With Hp = L L^T and w = L^-1 g, the terms
/// A Hp^-1 g are V^T w (and Ux^T w_x for the previous node's dynamics rows, as L^-T keeps
/// the state block apart), and dz = -L^-T (w + V nu + [0; Ux nu_prev]): one triangular
/// solve each way per node instead of two full solves.
bool backsolve(SqpWorkspace& ws, const std::vector<KeptVector>& g, const std::vector<KeptVector>& r,
               std::vector<KeptVector>& dz, KeptVector& multipliers) {
  const int N = ws.N, nx = ws.nx;
  ++ws.profile.backsolves;
  std::vector<KeptVector>& w = ws.w_scratch;
  w.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    w[k] = g[k];
    ws.nodes[k].solveL(w[k]);
  }
  std::vector<KeptVector>& rhs = ws.block_rhs;
  rhs.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
    rhs[k] = r[k];
    rhs[k].noalias() -= n.V.transpose() * w[k];
    if (k < N) rhs[k].tail(nx).noalias() -= ws.nodes[k + 1].Ux.transpose() * w[k + 1].tail(nx);
  }
  if (!ws.schur->solve(rhs, multipliers)) return false;
  for (int k = 0; k <= N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
    KeptVector& t = w[k];
    t.noalias() += n.V * multipliers.segment(n.offset, n.m);
    if (k > 0) {
      const NodeWorkspace& p = ws.nodes[k - 1];
      t.tail(nx).noalias() += n.Ux * multipliers.segment(p.offset + p.m - nx, nx);
    }
    n.solveLt(t);
    dz[k] = -t;
  }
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
bool refine(SqpWorkspace& ws, const OcpEvaluation& e, std::vector<KeptVector>& g, std::vector<KeptVector>& r,
            const std::vector<KeptVector>* delta_g = nullptr) {
  const int N = ws.N;
  double scale = 1.0;
  for (int k = 0; k <= N; ++k)
    scale = std::max({scale, ws.nodes[k].gp.cwiseAbs().maxCoeff(),
                      ws.nodes[k].rp.size() ? ws.nodes[k].rp.cwiseAbs().maxCoeff() : 0.0});
  double tolerance_g = SqpWorkspace::kRefinementTolerance * scale, tolerance_r = tolerance_g;
  if (ws.forcing_tolerance > 0.0) {
    KktResidual start;
    if (delta_g && static_cast<int>(ws.start_residual.size()) == N + 1) {
      start.constraints = ws.start_constraints;
      for (int k = 0; k <= N; ++k) {
        ws.start_residual[k] += (*delta_g)[k];
        start.stationarity = std::max(start.stationarity, ws.start_residual[k].cwiseAbs().maxCoeff());
      }
    } else {
      start = condensedResidual(ws, e, nullptr, ws.nu, g, r);
      ws.start_residual = g;
      ws.start_constraints = start.constraints;
    }
    tolerance_g = std::max(tolerance_g, ws.forcing_tolerance * start.stationarity);
    tolerance_r = std::max(tolerance_r, ws.forcing_tolerance * start.constraints);
  }
  KeptVector& dnu = ws.delta_nu;
  std::vector<KeptVector>& ddz = ws.delta_step;
  ddz.resize(N + 1);
  for (int round = 0; round < 3; ++round) {
    const KktResidual worst = condensedResidual(ws, e, &ws.step, ws.nu_new, g, r);
    if (worst.stationarity <= tolerance_g && worst.constraints <= tolerance_r) break;
    if (!backsolve(ws, g, r, ddz, dnu)) return false;
    for (int k = 0; k <= N; ++k) ws.step[k] += ddz[k];
    ws.nu_new += dnu;
  }
  return true;
}

/// The nodes' steps in their own variable order, the fixed variables' steps and the
/// fixed rows' multipliers, from the reordered step.
void finishStep(SqpWorkspace& ws) {
  for (int k = 0; k <= ws.N; ++k) {
    NodeWorkspace& n = ws.nodes[k];
    n.dz.resize(n.nz);
    n.dz(n.permutation()) = ws.step[k];
    for (std::size_t j = 0; j < n.fixed.size(); ++j) n.dz[n.fixed[j].var] = n.fixed_step[j];
    // A fixed row's multiplier from its variable's stationarity (the row's only entry).
    n.nu_fixed_new.resize(n.fixed_step.size());
    for (std::size_t j = 0; j < n.fixed.size(); ++j) {
      const FixedVariable& f = n.fixed[j];
      const double dual =
          n.Ht.row(f.var).dot(n.dz) + n.gt[f.var] + n.A.col(f.var).dot(ws.nu_new.segment(n.offset, n.m));
      n.nu_fixed_new[j] = -dual / f.coefficient;
    }
  }
}

/// The barrier terms of node n's inequalities condensed into its Hessian Ht and gradient
/// gt; records each row's nonzero columns for the slack steps.
void condenseInequalities(NodeWorkspace& n, const NodeEvaluation& ne, double mu) {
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
}

}  // namespace

void assembleEqualities(SqpWorkspace& ws, int k, const OcpEvaluation& e) {
  const int N = ws.N, nx = ws.nx;
  NodeWorkspace& n = ws.nodes[k];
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

bool condense(SqpWorkspace& ws, const OcpEvaluation& e, double regularization) {
  const auto t0 = Clock::now();
  for (int k = 0; k <= ws.N; ++k) {
    NodeWorkspace& n = ws.nodes[k];
    const NodeEvaluation& ne = e.nodes[k];
    n.Ht = ne.hessian;
    n.Ht.diagonal().array() += regularization;
    n.gt = ne.gradient;
    condenseInequalities(n, ne, ws.mu);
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
    if (!factorNode(n, ws.nx)) return false;
    // With Hp = L L^T the Schur blocks are V^T V, Ux^T Ux and V_x^T Ux.
    n.V = n.Ap.transpose();
    n.solveL(n.V);
    if (k > 0) {
      n.Ux = e.nodes[k - 1].defect_next.transpose();
      n.L.bottomRightCorner(ws.nx, ws.nx).triangularView<Eigen::Lower>().solveInPlace(n.Ux);
    }
  }
  ws.profile.condense_seconds += secondsSince(t0);
  ++ws.profile.condensations;
  return true;
}

bool solveCondensedKkt(SqpWorkspace& ws, const OcpEvaluation& e, bool factorize) {
  auto t0 = Clock::now();
  if (factorize) {
    if (!ws.schur->factorize(NodeSchurBlocks(ws))) return false;
    ws.profile.factorize_seconds += secondsSince(t0);
    ++ws.profile.factorizations;
  }
  t0 = Clock::now();
  // Everything below is in the reordered variables (u, x) of each node.
  const int N = ws.N;
  std::vector<KeptVector>& g = ws.kkt_g;
  std::vector<KeptVector>& r = ws.kkt_r;
  g.resize(N + 1);
  r.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    g[k] = ws.nodes[k].gp;
    r[k] = ws.nodes[k].rp;
  }
  ws.step.resize(N + 1);
  if (!backsolve(ws, g, r, ws.step, ws.nu_new)) return false;
  if (!refine(ws, e, g, r)) return false;
  finishStep(ws);
  ws.profile.solve_seconds += secondsSince(t0);
  return true;
}

bool resolveCondensedKkt(SqpWorkspace& ws, const OcpEvaluation& e, const std::vector<KeptVector>& delta_g) {
  const auto t0 = Clock::now();
  const int N = ws.N;
  std::vector<KeptVector>& zero = ws.kkt_r;  // free until refine() below takes it as scratch
  std::vector<KeptVector>& ddz = ws.delta_step;
  zero.resize(N + 1);
  ddz.resize(N + 1);
  for (int k = 0; k <= N; ++k) zero[k].setZero(ws.nodes[k].rp.size());
  KeptVector& dnu = ws.delta_nu;
  if (!backsolve(ws, delta_g, zero, ddz, dnu)) return false;
  for (int k = 0; k <= N; ++k) ws.step[k] += ddz[k];
  ws.nu_new += dnu;
  std::vector<KeptVector>& g = ws.kkt_g;  // scratch for refine()
  std::vector<KeptVector>& r = ws.kkt_r;
  g.resize(N + 1);
  if (!refine(ws, e, g, r, &delta_g)) return false;
  finishStep(ws);
  ws.profile.solve_seconds += secondsSince(t0);
  return true;
}

}  // namespace dwmpc::sqp
