// The joints' limits as constraint rows: torque (the URDF's effort, k < N), position and
// velocity (the URDF's or the problem's, k > 0: node 0 is the measurement). A limit of
// 1e19 or more is none. Each term gives its row count beside the code that adds the rows.
#include <dwmpc/ocp/ocp_problem.hpp>

#include "node_rows.hpp"

namespace dwmpc {

namespace {

bool hasPositionLimits(const Body& b) { return !(b.lower <= -1e19 && b.upper >= 1e19); }

}  // namespace

int OcpProblem::torqueLimitRowCount(int k) const {
  if (k == horizon()) return 0;
  int count = 0;
  for (int j : own_joints_) count += model_.bodies[j + 1].effort < 1e19;
  return count;
}

void OcpProblem::addTorqueLimitRows(OcpData&, int k, const OcpTrajectory& w, NodeEvaluation&,
                                    ConstraintRows& rows) const {
  if (k == horizon()) return;
  const int zt = 2 * ndof_, nt = static_cast<int>(own_joints_.size());
  for (int t = 0; t < nt; ++t) {
    const double e_lim = model_.bodies[own_joints_[t] + 1].effort;
    if (e_lim >= 1e19) continue;
    rows.add(w.tau[k][own_joints_[t]], -e_lim, e_lim)[zt + t] = 1.0;
  }
}

int OcpProblem::jointPositionLimitRowCount(int k) const {
  if (k == 0) return 0;
  int count = 0;
  for (int j : own_joints_) count += hasPositionLimits(model_.bodies[j + 1]);
  return count;
}

void OcpProblem::addJointPositionLimitRows(OcpData&, int k, const OcpTrajectory& w, NodeEvaluation&,
                                           ConstraintRows& rows) const {
  const int nt = static_cast<int>(own_joints_.size());
  for (int t = 0; t < nt && k > 0; ++t) {
    const Body& b = model_.bodies[own_joints_[t] + 1];
    if (!hasPositionLimits(b)) continue;
    rows.add(w.q[k][b.idx_q], b.lower, b.upper)[nbase_ + t] = 1.0;
  }
}

int OcpProblem::jointVelocityLimitRowCount(int k) const {
  if (k == 0) return 0;
  int count = 0;
  for (int j : own_joints_) count += model_.bodies[j + 1].velocity < 1e19;
  return count;
}

void OcpProblem::addJointVelocityLimitRows(OcpData&, int k, const OcpTrajectory& w, NodeEvaluation&,
                                           ConstraintRows& rows) const {
  const int n = ndof_, nt = static_cast<int>(own_joints_.size());
  for (int t = 0; t < nt && k > 0; ++t) {
    const Body& b = model_.bodies[own_joints_[t] + 1];
    if (b.velocity >= 1e19) continue;
    rows.add(w.v[k][b.idx_v], -b.velocity, b.velocity)[n + nbase_ + t] = 1.0;
  }
}

}  // namespace dwmpc
