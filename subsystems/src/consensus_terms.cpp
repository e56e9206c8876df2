// The consensus ADMM terms of a subsystem's cost (consensus_terms.hpp): the base twist and
// shared forces pulled to their targets, the proximal term, the exchanged sensitivities.
#include <dwmpc/ocp/ocp_problem.hpp>
#include <dwmpc/subsystems/consensus_terms.hpp>

namespace dwmpc {

namespace {

/// Where node k's forces start in z_k: after the state offsets and the own torques.
int forceOffset(const OcpProblem& p) { return 2 * p.ndof() + static_cast<int>(p.ownJoints().size()); }

/// One per thread: threads evaluate one problem at once into data of their own (OcpData).
VecX& stateOffsetScratch() {
  thread_local VecX dq;
  return dq;
}

}  // namespace

template <class Scalar, class Rotation>
void ConsensusNodeTerm::forEachStateOffset(const OcpProblem& p, int k, const OcpTrajectory& w,
                                           const VecX& q_anchor, const VecX& v_anchor, Scalar&& scalar,
                                           Rotation&& rotation) const {
  const int n = p.ndof();
  const std::vector<int>& dofs = p.dofs();
  VecX& dq = stateOffsetScratch();
  p.model().difference(q_anchor, w.q[k], dq);
  for (int i = 0; i < n; ++i) {
    const int d = dofs[i];
    scalar(n + i, w.v[k][d] - v_anchor[d]);
    if (p.ownsBase() && i >= 3 && i < 6) continue;  // rotation below
    scalar(i, dq[d]);
  }
  if (p.ownsBase()) rotation(Vec3(dq.segment<3>(3)));
}

template <class F>
void ConsensusNodeTerm::forEachTargetTerm(const OcpProblem& p, int k, const OcpTrajectory& w, bool twist,
                                          bool forces, F&& f) const {
  const ConsensusTerms& ct = terms;
  if (!ct.active) return;
  const int n = p.ndof();
  if (twist && p.nbase() == 6 && k > 0) {  // node 0 is the measurement
    const Vec6& target = ct.base_twist_target.at(k);
    for (int i = 0; i < 6; ++i) f(n + i, w.v[k][i] - target[i], ct.rho[i]);
  }
  if (forces && k < p.horizon() && ct.rho_force > 0.0 && !ct.force_target.empty()) {
    const int zl = forceOffset(p);
    const std::vector<int>& contacts = p.forceContacts();
    for (std::size_t cc = 0; cc < contacts.size(); ++cc) {
      const int c = contacts[cc];
      for (int a = 0; a < 3; ++a)
        f(zl + 3 * static_cast<int>(cc) + a, w.lambda[k][3 * c + a] - ct.force_target.at(k)[3 * c + a],
          ct.rho_force);
    }
  }
}

void ConsensusNodeTerm::addCosts(const OcpProblem& p, int k, const OcpTrajectory& w, NodeEvaluation& e) {
  if (!terms.active) return;
  addTargetCosts(p, k, w, e, true, false);
  addProximalCost(p, k, w, e);
  addSensitivityCost(p, k, w, e);
}

void ConsensusNodeTerm::addControlCosts(const OcpProblem& p, int k, const OcpTrajectory& w,
                                        NodeEvaluation& e) {
  addTargetCosts(p, k, w, e, false, true);
}

void ConsensusNodeTerm::addTargetCosts(const OcpProblem& p, int k, const OcpTrajectory& w, NodeEvaluation& e,
                                       bool twist, bool forces) const {
  forEachTargetTerm(p, k, w, twist, forces,
                    [&](int z, double r, double W) { addScalarResidual(e, r, W, z); });
}

void ConsensusNodeTerm::addProximalCost(const OcpProblem& p, int k, const OcpTrajectory& w,
                                        NodeEvaluation& e) const {
  const ConsensusTerms& ct = terms;
  if (k == 0 || ct.sigma <= 0.0 || ct.proximal_q.empty()) return;
  forEachStateOffset(
      p, k, w, ct.proximal_q.at(k), ct.proximal_v.at(k),
      [&](int z, double offset) { addScalarResidual(e, offset, ct.sigma, z); },
      [&](const Vec3& r) { addResidual(e, r, rightJacobianInverseSO3(r), Vec3::Constant(ct.sigma), 3); });
}

void ConsensusNodeTerm::addSensitivityCost(const OcpProblem& p, int k, const OcpTrajectory& w,
                                           NodeEvaluation& e) const {
  const ConsensusTerms& ct = terms;
  if (k == 0 || ct.sensitivity_gradient.empty()) return;
  const VecX& g = ct.sensitivity_gradient.at(k);
  forEachStateOffset(
      p, k, w, ct.sensitivity_q.at(k), ct.sensitivity_v.at(k),
      [&](int z, double offset) {
        e.cost += g[z] * offset;
        e.gradient[z] += g[z];
      },
      [&](const Vec3& r) {
        e.cost += g.segment<3>(3).dot(r);
        e.gradient.segment<3>(3) += rightJacobianInverseSO3(r).transpose() * g.segment<3>(3);
      });
  if (k == p.horizon() || g.size() == p.nx() || ct.sensitivity_lambda.empty()) return;
  const int zl = forceOffset(p);
  const std::vector<int>& contacts = p.forceContacts();
  for (std::size_t cc = 0; cc < contacts.size(); ++cc) {
    const int c = contacts[cc];
    for (int a = 0; a < 3; ++a) {
      const double price = g[p.nx() + 3 * c + a];
      e.cost += price * (w.lambda[k][3 * c + a] - ct.sensitivity_lambda.at(k)[3 * c + a]);
      e.gradient[zl + 3 * static_cast<int>(cc) + a] += price;
    }
  }
}

void ConsensusNodeTerm::targetGradient(const OcpProblem& p, int k, const OcpTrajectory& w, VecX& g) const {
  g.setZero(p.nz(k));
  forEachTargetTerm(p, k, w, true, true, [&](int z, double r, double W) { g[z] = W * r; });
}

void TargetGradientChange::keep(const ConsensusNodeTerm& term, const OcpProblem& p, const OcpTrajectory& w) {
  point_ = w;  // into its storage: no allocation once sizes settle
  gradient_.resize(p.horizon() + 1);
  change_.resize(p.horizon() + 1);
  for (int k = 0; k <= p.horizon(); ++k) term.targetGradient(p, k, w, gradient_[k]);
}

const std::vector<VecX>& TargetGradientChange::change(const ConsensusNodeTerm& term, const OcpProblem& p) {
  for (int k = 0; k <= p.horizon(); ++k) {
    VecX& change = change_[k];
    term.targetGradient(p, k, point_, change);
    change -= gradient_[k];
    gradient_[k] += change;  // what the re-solved linearisation's gradient now holds
  }
  return change_;
}

}  // namespace dwmpc
