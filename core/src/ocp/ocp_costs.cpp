// The OCP's tracking and regularisation costs: the base and joint references, the
// end effector and the swing feet along their paths, the joint torques, the forces.
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>

#include "node_rows.hpp"

namespace dwmpc {

using detail::kIdentity3;

namespace {

Vec3 weights3(const Vec3& w, double scale = 1.0) { return scale * w; }

}  // namespace

void OcpProblem::addStateCosts(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                               double scale) const {
  const NodeReference& ref = references_[k];
  const VecX& q = w.q[k];
  const VecX& v = w.v[k];
  const int n = ndof_;
  const OcpWeights& W = weights_;
  if (nbase_ > 0) {
    // Subsystems that share the base share its cost (CostShares::base).
    const double bs = scale * shares_.base;
    const Mat3 R = Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    addResidual(e, q.head<3>() - ref.base_position, kIdentity3, weights3(W.base_position, bs), 0);
    const Vec3 r_ori = logSO3(ref.base_orientation.normalized().toRotationMatrix().transpose() * R);
    addResidual(e, r_ori, rightJacobianInverseSO3(r_ori), weights3(W.base_orientation, bs), 3);
    addResidual(e, v.head<3>() - ref.base_linear_velocity, kIdentity3, weights3(W.base_linear_velocity, bs),
                n);
    addResidual(e, v.segment<3>(3) - ref.base_angular_velocity, kIdentity3,
                weights3(W.base_angular_velocity, bs), n + 3);
  }
  for (std::size_t t = 0; t < own_joints_.size(); ++t) {
    const Body& b = model_.bodies[own_joints_[t] + 1];
    const int zi = nbase_ + static_cast<int>(t);
    const double wq =
        W.joint_position_per_joint.size() ? W.joint_position_per_joint[own_joints_[t]] : W.joint_position;
    addScalarResidual(e, q[b.idx_q] - ref.joint_positions[own_joints_[t]], scale * wq, zi);
    addScalarResidual(e, v[b.idx_v], scale * W.joint_velocity, n + zi);
  }
  if (carries_end_effector_ && ref.track_end_effector)
    addFramePositionCost(data, end_effector_, ref.end_effector_position,
                         weights3(W.end_effector_position, scale), e);
  // Swing feet along their trajectories.
  for (int c : own_contacts_)
    if (!ref.stance[c] && !(c < static_cast<int>(ref.lifted.size()) && ref.lifted[c]))
      addFramePositionCost(data, contact_frames_[c], ref.foot_positions[c], weights3(W.foot_position, scale),
                           e);
}

void OcpProblem::addFramePositionCost(OcpData& data, int frame, const Vec3& target, const Vec3& W,
                                      NodeEvaluation& e) const {
  // The frame's world position against the target, its Jacobian over the own coordinates.
  const RobotData& d = data.robot;
  frameJacobian(model_, d, frame, data.J);
  for (int i = 0; i < ndof_; ++i) data.Jq.col(i) = data.J.block<3, 1>(0, dofs_[i]);
  addResidual(e, framePlacement(model_, d, frame).p - target, data.Jq, W, 0);
}

void OcpProblem::addControlCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) const {
  const int zt = 2 * ndof_, nt = static_cast<int>(own_joints_.size());
  for (int t = 0; t < nt; ++t) addScalarResidual(e, w.tau[k][own_joints_[t]], weights_.torque, zt + t);
}

void OcpProblem::addForceCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) const {
  const int zl = 2 * ndof_ + static_cast<int>(own_joints_.size());
  for (std::size_t cc = 0; cc < force_contacts_.size(); ++cc) {
    const int c = force_contacts_[cc];
    const double share = shares_.force.empty() ? 1.0 : shares_.force[c];
    for (int a = 0; a < 3; ++a)
      addScalarResidual(e, w.lambda[k][3 * c + a], share * weights_.contact_force,
                        zl + 3 * static_cast<int>(cc) + a);
  }
}

}  // namespace dwmpc
