// The legged terms of a node: a stance foot stays at its height and does not slip, and
// pushes inside its friction pyramid; a swing foot carries no force. Each term gives the
// number of rows it adds at node k beside the code that adds them.
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>

#include "node_rows.hpp"

namespace dwmpc {

using detail::kInf;

namespace {

constexpr int kFrictionRows = 5;  // |fx|, |fy| <= mu fz (four rows) and 0 <= fz <= fmax
constexpr int kNoForceRows = 3;   // a swing foot's force held at zero

}  // namespace

int OcpProblem::stanceRowCount() const {
  const int slip_rows = weights_.stance_foot_velocity > 0.0 ? 0 : 3;  // a cost instead
  return 1 + slip_rows;
}

void OcpProblem::addStanceRows(OcpData& data, int k, int c, NodeEvaluation& e, ConstraintRows& rows) const {
  // State rows: the node's kinematics are computed.
  const int n = ndof_;
  const RobotData& d = data.robot;
  MatX &J = data.J, &dvdq = data.dvdq;
  const NodeReference& ref = references_[k];
  const int f = contact_frames_[c];
  frameJacobian(model_, d, f, J);
  frameLinearVelocityDerivative(model_, d, f, dvdq);
  const Vec3 p = framePlacement(model_, d, f).p;
  const Vec3 vel = frameLinearVelocity(model_, d, f);
  auto height = rows.add(p.z(), ref.foot_positions[c].z(), ref.foot_positions[c].z());
  for (int i = 0; i < n; ++i) height[i] = J(2, dofs_[i]);
  if (weights_.stance_foot_velocity > 0.0) {
    // The slip depends on the state only: its Hessian block is the first 2n columns of z,
    // not the node's forces and torques (a 3 x nz outer product was 5 % of a Talos tick).
    KeptMatrix& Jslip = data.Jslip;
    Jslip.setZero(3, 2 * n);
    for (int i = 0; i < n; ++i) {
      Jslip.col(i) = dvdq.col(dofs_[i]);
      Jslip.col(n + i) = J.block<3, 1>(0, dofs_[i]);
    }
    addResidual(e, vel, Jslip, Vec3::Constant(weights_.stance_foot_velocity), 0);
  } else {
    for (int a = 0; a < 3; ++a) {
      auto r = rows.add(vel[a], -limits_.slip_tolerance, limits_.slip_tolerance);
      for (int i = 0; i < n; ++i) {
        r[i] = dvdq(a, dofs_[i]);
        r[n + i] = J(a, dofs_[i]);
      }
    }
  }
}

void OcpProblem::addFrictionRows(const Vec3& lam, int zf, ConstraintRows& rows) const {
  // Linearised friction pyramid |fx|, |fy| <= mu fz and 0 <= fz <= fmax on the forces at zf.
  const double mu = limits_.friction;
  for (int axis = 0; axis < 2; ++axis) {
    for (double sign : {1.0, -1.0}) {
      auto r = rows.add(sign * lam[axis] - mu * lam.z(), -kInf, 0.0);
      r[zf + axis] = sign;
      r[zf + 2] = -mu;
    }
  }
  rows.add(lam.z(), 0.0, limits_.max_normal_force)[zf + 2] = 1.0;
}

int OcpProblem::contactRowCount(int k) const {
  const NodeReference& ref = references_[k];
  int count = 0;
  if (k < horizon()) {
    // The initial state is fixed by the measurement: at node 0 only the forces.
    for (int c : own_contacts_)
      count += ref.stance[c] ? (k == 0 ? kFrictionRows : stanceRowCount() + kFrictionRows) : kNoForceRows;
  } else {
    for (int c : own_contacts_) count += ref.stance[c] ? stanceRowCount() : 0;
  }
  return count;
}

void OcpProblem::addContactRows(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                                ConstraintRows& rows) const {
  const NodeReference& ref = references_[k];
  if (k == horizon()) {
    // The last state too: without these rows the plan ends with stance legs jerked by
    // their last contact forces (nothing holds the feet at node N), an artefact that the
    // other subsystems see through the joint accelerations they take as parameters.
    for (int c : own_contacts_)
      if (ref.stance[c]) addStanceRows(data, k, c, e, rows);
    return;
  }
  const int zl = 2 * ndof_ + static_cast<int>(own_joints_.size());
  for (std::size_t cc = 0; cc < own_contacts_.size(); ++cc) {
    const int c = own_contacts_[cc];
    const int zf = zl + 3 * static_cast<int>(cc);
    const Vec3 lam = w.lambda[k].segment<3>(3 * c);
    if (ref.stance[c] && k == 0) {
      // The initial state is fixed by the measurement: state-only constraints there
      // would be redundant with it (or infeasible); only the forces are constrained.
      addFrictionRows(lam, zf, rows);
    } else if (ref.stance[c]) {
      addStanceRows(data, k, c, e, rows);
      addFrictionRows(lam, zf, rows);
    } else {
      for (int a = 0; a < 3; ++a) rows.add(lam[a], 0.0, 0.0)[zf + a] = 1.0;
    }
  }
}

int OcpProblem::sharedContactRowCount(int k) const {
  if (k == horizon()) return 0;
  int count = 0;
  for (int c : shared_contacts_) count += references_[k].stance[c] ? kFrictionRows : kNoForceRows;
  return count;
}

void OcpProblem::addSharedContactRows(OcpData&, int k, const OcpTrajectory& w, NodeEvaluation&,
                                      ConstraintRows& rows) const {
  // Their owner keeps the feet in place; here only the forces' pyramid.
  if (k == horizon()) return;
  const int zl = 2 * ndof_ + static_cast<int>(own_joints_.size());
  for (std::size_t cc = 0; cc < shared_contacts_.size(); ++cc) {
    const int c = shared_contacts_[cc];
    const int zf = zl + 3 * static_cast<int>(own_contacts_.size() + cc);
    const Vec3 lam = w.lambda[k].segment<3>(3 * c);
    if (references_[k].stance[c])
      addFrictionRows(lam, zf, rows);
    else
      for (int a = 0; a < 3; ++a) rows.add(lam[a], 0.0, 0.0)[zf + a] = 1.0;
  }
}

}  // namespace dwmpc
