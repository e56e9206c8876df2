#include "optimality.hpp"

#include <algorithm>
#include <cmath>

namespace dwmpc::sqp {

double stationarity(const SqpWorkspace& ws, const OcpEvaluation& e) {
  const int nx = ws.nx;
  double worst = 0.0, mult_sum = 0.0;
  int mult_count = 0;
  for (int k = 0; k <= ws.N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
    VecX g = e.nodes[k].gradient;
    g.noalias() += n.A.transpose() * ws.nu.segment(n.offset, n.m);
    if (k > 0) {
      const NodeWorkspace& p = ws.nodes[k - 1];
      g.head(nx).noalias() += e.nodes[k - 1].defect_next.transpose() * ws.nu.segment(p.offset + p.m - nx, nx);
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
  mult_sum += ws.nu.cwiseAbs().sum();
  mult_count += static_cast<int>(ws.nu.size());
  const double smax = 100.0;
  const double sd = std::max(smax, mult_sum / std::max(1, mult_count)) / smax;
  return worst / sd;
}

double complementarity(const SqpWorkspace& ws, const OcpEvaluation& e) {
  double worst = 0.0;
  for (int k = 0; k <= ws.N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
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

}  // namespace dwmpc::sqp
