#pragma once
// Forward kinematics, frame placements and world-aligned frame Jacobians.

#include <dwmpc/model/robot_data.hpp>

namespace dwmpc {

/// Body poses, world motion subspace columns and world inertias at q.
void forwardKinematics(const RobotModel& model, RobotData& data, const VecX& q);
/// As above plus body twists at (q, v).
void forwardKinematics(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v);

/// World placement of a frame; requires forwardKinematics at the same q.
Transform framePlacement(const RobotModel& model, const RobotData& data, int frame);

/// World-aligned Jacobian of a frame (6 x nv, rows: linear velocity of the frame origin
/// in world coordinates, then angular velocity in world coordinates); requires
/// forwardKinematics at the same q. J must be 6 x nv; it is overwritten.
void frameJacobian(const RobotModel& model, const RobotData& data, int frame, Eigen::Ref<MatX> J);

/// Stack of the linear parts of the contact frames' Jacobians (3 nc x nv).
void contactJacobian(const RobotModel& model, const RobotData& data, const std::vector<int>& contact_frames,
                     Eigen::Ref<MatX> Jc);

/// Linear velocity (world) of a frame origin; requires forwardKinematics with v.
Vec3 frameLinearVelocity(const RobotModel& model, const RobotData& data, int frame);

/// d(frame origin's world linear velocity)/dq in the tangent space (3 x nv, overwritten);
/// the derivative with respect to v is the linear part of the frame Jacobian. Requires
/// forwardKinematics with v.
void frameLinearVelocityDerivative(const RobotModel& model, const RobotData& data, int frame,
                                   Eigen::Ref<MatX> dv_dq);

/// Total mass and centre of mass in world coordinates at q.
struct CenterOfMass {
  double mass = 0.0;
  Vec3 position = Vec3::Zero();
};
CenterOfMass centerOfMass(const RobotModel& model, RobotData& data, const VecX& q);

}  // namespace dwmpc
