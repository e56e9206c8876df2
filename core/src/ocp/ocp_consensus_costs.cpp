// The consensus ADMM terms of a subsystem's cost (consensus_terms.hpp): the base twist and
// shared forces pulled to their targets, the proximal term, the exchanged sensitivities;
// and the force regularisation, whose share the split sets.
#include <dwmpc/ocp/ocp_problem.hpp>

#include "node_rows.hpp"

namespace dwmpc {

using detail::addScalarResidual;

template <class Scalar, class Rotation>
void OcpProblem::forEachStateOffset(int k, const OcpTrajectory& w, const VecX& q_anchor, const VecX& v_anchor,
                                    Scalar&& scalar, Rotation&& rotation) {
  const int n = ndof_;
  model_.difference(q_anchor, w.q[k], dq_prox_);
  for (int i = 0; i < n; ++i) {
    const int d = dofs_[i];
    scalar(n + i, w.v[k][d] - v_anchor[d]);
    if (nbase_ > 0 && i >= 3 && i < 6) continue;  // rotation below
    scalar(i, dq_prox_[d]);
  }
  if (nbase_ > 0) rotation(Vec3(dq_prox_.segment<3>(3)));
}

template <class F>
void OcpProblem::forEachTargetTerm(int k, const OcpTrajectory& w, bool twist, bool forces, F&& f) const {
  const ConsensusTerms& ct = consensus_;
  if (!ct.active) return;
  const int n = ndof_;
  if (twist && nbase_ == 6 && k > 0) {  // node 0 is the measurement
    const Vec6& target = ct.base_twist_target.at(k);
    for (int i = 0; i < 6; ++i) f(n + i, w.v[k][i] - target[i], ct.rho[i]);
  }
  if (forces && k < horizon() && ct.rho_force > 0.0 && !ct.force_target.empty()) {
    const int zl = 2 * n + static_cast<int>(own_joints_.size());
    for (std::size_t cc = 0; cc < force_contacts_.size(); ++cc) {
      const int c = force_contacts_[cc];
      for (int a = 0; a < 3; ++a)
        f(zl + 3 * static_cast<int>(cc) + a, w.lambda[k][3 * c + a] - ct.force_target.at(k)[3 * c + a],
          ct.rho_force);
    }
  }
}

void OcpProblem::addConsensusCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  const ConsensusTerms& ct = consensus_;
  if (!ct.active || k == 0) return;
  forEachTargetTerm(k, w, true, false, [&](int z, double r, double W) { addScalarResidual(e, r, W, z); });
  if (ct.sigma > 0.0 && !ct.proximal_q.empty()) {
    forEachStateOffset(
        k, w, ct.proximal_q.at(k), ct.proximal_v.at(k),
        [&](int z, double offset) { addScalarResidual(e, offset, ct.sigma, z); },
        [&](const Vec3& r) { addResidual(e, r, rightJacobianInverseSO3(r), Vec3::Constant(ct.sigma), 3); });
  }
}

void OcpProblem::addSensitivityCost(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  const ConsensusTerms& ct = consensus_;
  if (!ct.active || k == 0 || ct.sensitivity_gradient.empty()) return;
  const VecX& g = ct.sensitivity_gradient.at(k);
  forEachStateOffset(
      k, w, ct.sensitivity_q.at(k), ct.sensitivity_v.at(k),
      [&](int z, double offset) {
        e.cost += g[z] * offset;
        e.gradient[z] += g[z];
      },
      [&](const Vec3& r) {
        e.cost += g.segment<3>(3).dot(r);
        e.gradient.segment<3>(3) += rightJacobianInverseSO3(r).transpose() * g.segment<3>(3);
      });
  if (k == horizon() || g.size() == nx() || ct.sensitivity_lambda.empty()) return;
  const int zl = 2 * ndof_ + static_cast<int>(own_joints_.size());
  for (std::size_t cc = 0; cc < force_contacts_.size(); ++cc) {
    const int c = force_contacts_[cc];
    for (int a = 0; a < 3; ++a) {
      const double price = g[nx() + 3 * c + a];
      e.cost += price * (w.lambda[k][3 * c + a] - ct.sensitivity_lambda.at(k)[3 * c + a]);
      e.gradient[zl + 3 * static_cast<int>(cc) + a] += price;
    }
  }
}

void OcpProblem::consensusTargetGradient(int k, const OcpTrajectory& w, VecX& g) const {
  g.setZero(nz(k));
  forEachTargetTerm(k, w, true, true, [&](int z, double r, double W) { g[z] = W * r; });
}

void OcpProblem::addForceCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  // The regularisation, then the consensus terms: each entry's sum in this order (with
  // fused multiply-adds the order shows in the last bit).
  const ConsensusTerms& ct = consensus_;
  const int zl = 2 * ndof_ + static_cast<int>(own_joints_.size());
  for (std::size_t cc = 0; cc < force_contacts_.size(); ++cc) {
    const int c = force_contacts_[cc];
    const double share = ct.force_share.empty() ? 1.0 : ct.force_share[c];
    for (int a = 0; a < 3; ++a)
      addScalarResidual(e, w.lambda[k][3 * c + a], share * weights_.contact_force,
                        zl + 3 * static_cast<int>(cc) + a);
  }
  forEachTargetTerm(k, w, false, true, [&](int z, double r, double W) { addScalarResidual(e, r, W, z); });
}

const std::vector<int>& OcpProblem::parameterDofs() const { return step_->parameterDofs(); }

void OcpProblem::setCouplingRows(std::vector<int> rows) {
  step_->setCouplingRows(std::move(rows));
  coupling_.assign(horizon(), MatX());
  adjoint_.assign(horizon(), MatX());
}

std::vector<int> OcpProblem::pricedRows() const {
  std::vector<int> rows;
  for (int i : step_->pricedRows()) rows.push_back(dofs_[i]);
  return rows;
}

}  // namespace dwmpc
