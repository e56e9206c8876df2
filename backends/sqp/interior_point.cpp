#include "interior_point.hpp"

#include <algorithm>
#include <cmath>

#include "condensed_kkt.hpp"

namespace dwmpc::sqp {

namespace {

/// Splits the node's equalities into rows that fix one control variable and the rest;
/// the variables left in the factor are ordered (free controls, state).
void findFixedVariables(SqpWorkspace& ws, NodeWorkspace& n, const NodeEvaluation& ne) {
  const int nx = ws.nx;
  n.fixed.clear();
  n.kept.clear();
  ws.is_fixed.assign(n.nz, 0);
  for (int i : n.eq) {
    int var = -1, count = 0;
    const auto row = ne.c_z.row(i);
    for (int a = 0; a < n.nz && count < 2; ++a)
      if (row[a] != 0.0) {
        var = a;
        ++count;
      }
    if (count == 1 && var >= nx && !ws.is_fixed[var]) {
      ws.is_fixed[var] = 1;
      n.fixed.push_back({i, var, row[var]});
    } else {
      n.kept.push_back(i);
    }
  }
  n.perm.clear();
  for (int a = nx; a < n.nz; ++a)
    if (!ws.is_fixed[a]) n.perm.push_back(a);
  for (int a = 0; a < nx; ++a) n.perm.push_back(a);
}

/// Slacks at the constraint values moved a margin inside their bounds; duals mu / gap.
void initSlacks(NodeWorkspace& n, const NodeEvaluation& ne, double mu) {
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

}  // namespace

void partition(SqpWorkspace& ws, const OcpEvaluation& e) {
  for (int k = 0; k <= ws.N; ++k) {
    NodeWorkspace& n = ws.nodes[k];
    const NodeEvaluation& ne = e.nodes[k];
    std::vector<int>& eq = ws.eq_scratch;
    std::vector<int>& in = ws.in_scratch;
    eq.clear();
    in.clear();
    for (int i = 0; i < ne.c.size(); ++i) (ne.lower[i] == ne.upper[i] ? eq : in).push_back(i);
    const bool changed = eq != n.eq || in != n.in;
    n.eq = eq;
    n.in = in;
    n.nz = ws.ocp->nz(k);
    ws.fixed_before = n.fixed;  // a copy into the scratch: each node keeps its own storage
    findFixedVariables(ws, n, ne);
    if (n.fixed != ws.fixed_before || !ws.warm) n.nu_fixed = VecX::Zero(static_cast<int>(n.fixed.size()));
    n.m = ws.initRows(k) + static_cast<int>(n.kept.size()) + ws.dynRows(k);
    if (changed || !ws.warm) initSlacks(n, ne, ws.mu);
  }
  int off = 0;
  for (auto& n : ws.nodes) {
    n.offset = off;
    off += n.m;
  }
  if (ws.nu.size() != off) ws.nu = VecX::Zero(off);
}

void slackSteps(SqpWorkspace& ws, const OcpEvaluation& e, double& alpha_primal, double& alpha_dual) {
  const double mu = ws.mu;
  const double tau = std::max(0.99, 1.0 - mu);
  alpha_primal = alpha_dual = 1.0;
  for (int k = 0; k <= ws.N; ++k) {
    NodeWorkspace& n = ws.nodes[k];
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

void acceptSlacks(SqpWorkspace& ws, double alpha_primal, double alpha_dual) {
  for (auto& n : ws.nodes) {
    n.nu_fixed += alpha_primal * (n.nu_fixed_new - n.nu_fixed);
    n.s += alpha_primal * n.ds;
    n.zl += alpha_dual * n.dzl;
    n.zu += alpha_dual * n.dzu;
  }
  ws.nu += alpha_primal * (ws.nu_new - ws.nu);
}

void solveQp(SqpWorkspace& ws, const OcpEvaluation& e, std::vector<VecX>& dz_total, double& alpha_p,
             double& alpha_d, int iterations, double regularization) {
  const int N = ws.N, nx = ws.nx;
  OcpEvaluation& lin = ws.qp;
  lin = e;
  for (int k = 0; k <= N; ++k) dz_total[k] = VecX::Zero(ws.nodes[k].nz);
  for (int inner = 0;; ++inner) {
    for (int k = 0; k <= N; ++k) dz_total[k] += alpha_p * ws.nodes[k].dz;
    acceptSlacks(ws, alpha_p, alpha_d);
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
    for (int k = 0; k <= N; ++k) assembleEqualities(ws, k, lin);
    if (!condense(ws, lin, regularization) || !solveCondensedKkt(ws, lin)) break;  // keep what we have
    slackSteps(ws, lin, alpha_p, alpha_d);
    double step = 0.0;
    for (int k = 0; k <= N; ++k) step = std::max(step, ws.nodes[k].dz.cwiseAbs().maxCoeff());
    if (alpha_p * step < 1e-9) break;
  }
}

}  // namespace dwmpc::sqp
