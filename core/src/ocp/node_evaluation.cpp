// A node's evaluation: the violation of a whole evaluation, and the least-squares helper
// of the terms (node_evaluation.hpp).
#include <algorithm>
#include <cmath>
#include <dwmpc/ocp/node_evaluation.hpp>

namespace dwmpc {

double OcpEvaluation::violation() const {
  double v = initial_defect.size() ? initial_defect.cwiseAbs().maxCoeff() : 0.0;
  for (const auto& n : nodes) {
    if (n.defect.size()) v = std::max(v, n.defect.cwiseAbs().maxCoeff());
    for (int i = 0; i < n.c.size(); ++i) v = std::max({v, n.lower[i] - n.c[i], n.c[i] - n.upper[i]});
  }
  return v;
}

bool OcpEvaluation::ok() const {
  for (const auto& n : nodes)
    if (!n.dynamics_ok || !std::isfinite(n.cost)) return false;
  return true;
}

void addResidual(NodeEvaluation& e, const Vec3& r, const Eigen::Ref<const MatX>& J, const Vec3& W,
                 int offset) {
  const int m = static_cast<int>(r.size()), w = static_cast<int>(J.cols());
  for (int i = 0; i < m; ++i) {
    if (W[i] == 0.0) continue;
    e.cost += 0.5 * W[i] * r[i] * r[i];
    e.gradient.segment(offset, w) += W[i] * r[i] * J.row(i).transpose();
    e.hessian.block(offset, offset, w, w).noalias() += W[i] * J.row(i).transpose() * J.row(i);
  }
}

}  // namespace dwmpc
