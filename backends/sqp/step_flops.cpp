#include "step_flops.hpp"

namespace dwmpc::sqp {

namespace {

// Dense kernel counts (a multiply-add is two operations).
double cholesky(double n) { return n * n * n / 3.0; }
double triangularSolve(double n, double rhs) { return n * n * rhs; }
double product(double rows, double inner, double cols) { return 2.0 * rows * inner * cols; }
double lowerRankUpdate(double n, double inner) { return n * (n + 1.0) * inner; }  // lower triangle of X^T X

/// The node factor's triangular solves on `rhs` columns: by block when it is split.
double nodeSolve(const NodeWorkspace& n, double rhs) {
  const double s = static_cast<double>(n.perm.size());
  if (!n.split) return triangularSolve(s, rhs);
  return triangularSolve(n.free, rhs) + triangularSolve(s - n.free, rhs);
}

}  // namespace

StepFlops countStepFlops(const SqpWorkspace& ws) {
  StepFlops f;
  const double nx = ws.nx;
  const StepProfile& p = ws.profile;
  double condense = 0.0, factorize = 0.0, backsolve = 0.0, residual = 0.0, start_residual = 0.0;
  for (int k = 0; k <= ws.N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
    const double s = static_cast<double>(n.perm.size()), m = n.m;
    // condense: each inequality row's outer product into Ht, the fixed steps, the factor,
    // V = L^-1 Ap^T and Ux = L_xx^-1 D_{k-1}^T.
    for (std::size_t j = 0; j + 1 < n.in_start.size(); ++j) {
      const double c = n.in_start[j + 1] - n.in_start[j];
      condense += 3.0 * c * c + 2.0 * c;
    }
    condense += static_cast<double>(n.fixed.size()) * 2.0 * (s + m);
    condense += n.split ? cholesky(n.free) + cholesky(s - n.free) : cholesky(s);
    condense += nodeSolve(n, m);
    if (k > 0) condense += triangularSolve(nx, nx);
    // factorize: Y's blocks (V^T V, Ux^T Ux of the next node, V_x^T Ux) and the block
    // Cholesky (the rank update of the block above, the pivot, the block below it).
    factorize += lowerRankUpdate(m, s);
    if (k < ws.N) {
      const double m_next = ws.nodes[k + 1].m;
      factorize += lowerRankUpdate(nx, nx) + product(m_next, nx, nx);
      factorize += triangularSolve(nx, m_next);
    }
    if (k > 0) factorize += lowerRankUpdate(m, nx);
    factorize += cholesky(m);
    // One back-solve: L^-1 g, the Schur right-hand side, the Schur factor both ways, the
    // step from the multipliers, L^-T.
    backsolve += 2.0 * nodeSolve(n, 1.0) + 2.0 * product(s, m, 1.0) + 2.0 * triangularSolve(m, 1.0);
    if (k < ws.N) backsolve += product(nx, nx, 1.0);
    if (k > 0) backsolve += product(nx, nx, 1.0) + 2.0 * product(m, nx, 1.0);
    // A residual at a step: Ap^T y, D^T y, Hp dz, Ap dz, D dz; at the linearisation point
    // the first two only.
    const double at_point = product(s, m, 1.0) + (k > 0 ? product(nx, nx, 1.0) : 0.0);
    start_residual += at_point;
    residual += at_point + product(s, s, 1.0) + product(m, s, 1.0) + (k < ws.N ? product(nx, nx, 1.0) : 0.0);
  }
  f.condense = p.condensations * condense;
  f.factorize = p.factorizations * factorize;
  f.solve =
      p.backsolves * backsolve + p.residual_passes * residual + p.start_residual_passes * start_residual;
  return f;
}

}  // namespace dwmpc::sqp
