#include "rti_linearisation.hpp"

namespace dwmpc::sqp {

void keepLinearisation(SqpWorkspace& ws, const OcpTrajectory& w) {
  const int N = ws.N;
  Linearisation& l = ws.last_rti;
  l.point = w;
  l.s.resize(N + 1);
  l.zl.resize(N + 1);
  l.zu.resize(N + 1);
  l.nu_fixed.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    l.s[k] = ws.nodes[k].s;
    l.zl[k] = ws.nodes[k].zl;
    l.zu[k] = ws.nodes[k].zu;
    l.nu_fixed[k] = ws.nodes[k].nu_fixed;
  }
  l.nu = ws.nu;
  l.valid = true;
}

void restoreLinearisation(SqpWorkspace& ws, const std::vector<VecX>& gradient_change,
                          std::vector<KeptVector>& delta_gp) {
  const int N = ws.N;
  Linearisation& l = ws.last_rti;
  delta_gp.resize(N + 1);  // per node: the last node has no controls, a shared one would be reallocated
  for (int k = 0; k <= N; ++k) {
    NodeWorkspace& n = ws.nodes[k];
    const VecX& change = gradient_change[k];
    n.s = l.s[k];
    n.zl = l.zl[k];
    n.zu = l.zu[k];
    n.nu_fixed = l.nu_fixed[k];
    ws.ev.nodes[k].gradient += change;
    n.gt += change;
    delta_gp[k] = change(n.permutation());
    n.gp += delta_gp[k];
  }
  ws.nu = l.nu;
}

}  // namespace dwmpc::sqp
