#include "sqp_diagnostics.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace dwmpc::sqp {

void diagnostic(const SqpWorkspace& ws, const char* format, ...) {
  char line[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  if (ws.diagnostics)
    ws.diagnostics(line);
  else
    std::printf("%s\n", line);
}

void printStepAccuracy(const SqpWorkspace& ws) {
  double lin = 0.0;  // linearised equality residual after the step: accuracy of the solve
  int worst_k = -1;
  for (int k = 0; k <= ws.N; ++k) {
    VecX res = ws.nodes[k].r + ws.nodes[k].A * ws.nodes[k].dz;
    if (k < ws.N) res.tail(ws.nx) += ws.ev.nodes[k].defect_next * ws.nodes[k + 1].dz.head(ws.nx);
    if (res.size() && res.cwiseAbs().maxCoeff() > lin) {
      lin = res.cwiseAbs().maxCoeff();
      worst_k = k;
    }
  }
  diagnostic(ws, "      linearised residual %.3e at node %d", lin, worst_k);
  double worst = 0.0;  // the most violated path constraint or dynamics defect (row -2)
  int wk = -1, wi = -1;
  for (int k = 0; k <= ws.N; ++k) {
    const auto& ne = ws.ev.nodes[k];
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
  diagnostic(ws, "      worst violation %.3e at node %d row %d", worst, wk, wi);
}

}  // namespace dwmpc::sqp
