#include "filter_line_search.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "sqp_diagnostics.hpp"

namespace dwmpc::sqp {

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

/// Infeasibility theta (l1 norm of all equality residuals, slack equations included) and
/// the barrier objective phi, at slacks s + alpha ds: the two filter measures.
void measures(const SqpWorkspace& ws, const OcpEvaluation& e, double alpha, double& theta, double& phi) {
  const double mu = ws.mu;
  phi = e.cost;
  theta = e.initial_defect.lpNorm<1>();
  for (int k = 0; k <= ws.N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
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
double barrierSlope(const SqpWorkspace& ws, const OcpEvaluation& e) {
  const double mu = ws.mu;
  double d = 0.0;
  for (int k = 0; k <= ws.N; ++k) {
    const NodeWorkspace& n = ws.nodes[k];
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

}  // namespace

bool filterLineSearch(SqpWorkspace& ws, OcpTrajectory& w, const std::vector<VecX>& dz, double& alpha,
                      bool print) {
  StageNlp& ocp = *ws.ocp;
  double theta0, phi0;
  measures(ws, ws.ev, 0.0, theta0, phi0);
  if (ws.theta_max < 0) ws.theta_max = 1e4 * std::max(1.0, theta0);
  const double theta_min = 1e-4 * std::max(1.0, ws.theta_max * 1e-4);
  const double slope = barrierSlope(ws, ws.ev);
  if (print) diagnostic(ws, "      theta %.3e phi %.6e slope %.3e", theta0, phi0, slope);
  for (int ls = 0; ls < 25; ++ls) {
    OcpTrajectory trial = w;
    ocp.retract(trial, dz, alpha);
    ocp.evaluate(trial, ws.trial);
    if (ws.trial.ok()) {
      double theta, phi;
      measures(ws, ws.trial, alpha, theta, phi);
      const bool f_type = theta0 <= theta_min && slope < 0;
      // Armijo up to phi's round-off: near a solution the predicted decrease can be below
      // it (slope -8e-9 at phi 1.2e4), and every alpha would fail (the line search then
      // shrank alpha to 1e-7 and failed: a front/back study start, seed 7).
      const bool ok =
          f_type ? phi <= phi0 + 1e-4 * alpha * slope + 10.0 * kEpsilon * std::abs(phi0)
                 : theta <= ws.theta_max && (theta <= (1 - 1e-5) * theta0 || phi <= phi0 - 1e-5 * theta0);
      if (ok) {
        w = std::move(trial);
        return true;
      }
    }
    alpha *= 0.5;
  }
  return false;
}

}  // namespace dwmpc::sqp
