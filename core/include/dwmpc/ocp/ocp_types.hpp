#pragma once
// What defines one optimal control problem besides the robot: weights, limits, the
// per-node references and contact schedule, and the trajectory it is evaluated at.

#include <dwmpc/model/spatial.hpp>
#include <vector>

namespace dwmpc {

/// Diagonal cost weights (per entry). Defaults: the figures that worked for the paper's
/// authors (design-notes section 2).
struct OcpWeights {
  Vec3 base_position = Vec3(1e1, 1e1, 1e3);
  Vec3 base_orientation = Vec3(1e3, 1e3, 0.0);
  Vec3 base_linear_velocity = Vec3(1e3, 1e3, 1e3);
  Vec3 base_angular_velocity = Vec3(1e2, 1e2, 2e2);
  double joint_position = 10.0;
  VecX joint_position_per_joint;  // nj entries overriding joint_position; empty: uniform
  double joint_velocity = 1.0;
  double torque = 1e-2;
  double contact_force = 2e-2;
  Vec3 foot_position = Vec3(1e4, 1e4, 1e5);  // swing feet along their trajectories
  double terminal_scale = 1.0;               // state terms at the last node
  /// > 0: stance feet do not slip by an L2 penalty on their velocity with this weight,
  /// instead of the hard bound OcpLimits::slip_tolerance (the authors slacked theirs). Soft,
  /// a landing or a push cannot make the first nodes infeasible.
  double stance_foot_velocity = 0.0;
  /// The end effector's world position against NodeReference::end_effector_position, at
  /// the nodes that track it (OcpProblem::setEndEffector names the frame).
  Vec3 end_effector_position = Vec3::Constant(1e4);
};

struct OcpLimits {
  double friction = 0.5;            // linearised pyramid |fx|, |fy| <= mu fz
  double max_normal_force = 500.0;  // fz in [0, max]
  double slip_tolerance = 5e-3;     // |stance foot velocity| <= tolerance per axis [m/s]
};

/// References and contact schedule at one node.
struct NodeReference {
  Vec3 base_position = Vec3::Zero();
  Quat base_orientation = Quat::Identity();
  Vec3 base_linear_velocity = Vec3::Zero();   // world frame
  Vec3 base_angular_velocity = Vec3::Zero();  // base frame
  VecX joint_positions;                       // nj
  std::vector<bool> stance;                   // per contact frame
  std::vector<Vec3> foot_positions;           // per contact frame: swing target; z is the stance height
  std::vector<bool> lifted;                   // per contact frame (empty: none): off the ground, no target
  bool track_end_effector = false;            // with the frame set by OcpProblem::setEndEffector
  Vec3 end_effector_position = Vec3::Zero();  // world frame
};

/// A trajectory of the whole robot over the horizon: full states at N + 1 nodes and the
/// controls (tau of every joint, lambda of every contact) at N nodes. A subsystem's
/// variables are entries of it; the rest are its parameters.
struct OcpTrajectory {
  std::vector<VecX> q, v;    // N + 1 entries, nq and nv
  std::vector<VecX> tau;     // N entries, nj
  std::vector<VecX> lambda;  // N entries, 3 per contact frame
  std::vector<VecX> a;       // N entries, nv: accelerations (parameters of other subsystems)
};

}  // namespace dwmpc
