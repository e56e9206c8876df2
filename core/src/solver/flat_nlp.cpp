#include <dwmpc/solver/flat_nlp.hpp>

namespace dwmpc {

void flatten(const StageNlp& problem, const OcpEvaluation& e, FlatNlp& out) {
  const int N = problem.horizon(), nx = problem.nx();
  out.node_offset.assign(N + 2, 0);
  for (int k = 0; k <= N; ++k) out.node_offset[k + 1] = out.node_offset[k] + problem.nz(k);
  const int n = out.node_offset[N + 1];
  out.variables = n;
  out.cost = e.cost;
  out.gradient.resize(n);

  int rows = nx;
  for (int k = 0; k <= N; ++k) rows += static_cast<int>(e.nodes[k].c.size()) + (k < N ? nx : 0);
  out.g.resize(rows);
  out.lower.resize(rows);
  out.upper.resize(rows);

  std::vector<Eigen::Triplet<double>> jac, hess;
  auto addBlock = [](std::vector<Eigen::Triplet<double>>& t, const MatX& B, int r0, int c0, int ncols) {
    for (int j = 0; j < ncols; ++j)
      for (int i = 0; i < B.rows(); ++i)
        if (B(i, j) != 0.0) t.emplace_back(r0 + i, c0 + j, B(i, j));
  };

  int row = 0;
  out.g.head(nx) = e.initial_defect;
  out.lower.head(nx).setZero();
  out.upper.head(nx).setZero();
  addBlock(jac, e.initial_defect_z, 0, 0, nx);
  row = nx;
  for (int k = 0; k <= N; ++k) {
    const NodeEvaluation& ne = e.nodes[k];
    const int off = out.node_offset[k], nz = problem.nz(k);
    out.gradient.segment(off, nz) = ne.gradient;
    addBlock(hess, ne.hessian, off, off, nz);
    const int m = static_cast<int>(ne.c.size());
    out.g.segment(row, m) = ne.c;
    out.lower.segment(row, m) = ne.lower;
    out.upper.segment(row, m) = ne.upper;
    addBlock(jac, ne.c_z, row, off, nz);
    row += m;
    if (k < N) {
      out.g.segment(row, nx) = ne.defect;
      out.lower.segment(row, nx).setZero();
      out.upper.segment(row, nx).setZero();
      addBlock(jac, ne.defect_z, row, off, nz);
      addBlock(jac, ne.defect_next, row, out.node_offset[k + 1], nx);
      row += nx;
    }
  }
  out.jacobian.resize(rows, n);
  out.jacobian.setFromTriplets(jac.begin(), jac.end());
  out.hessian.resize(n, n);
  out.hessian.setFromTriplets(hess.begin(), hess.end());
}

}  // namespace dwmpc
