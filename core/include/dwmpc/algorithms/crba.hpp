#pragma once
// Composite rigid body algorithm: the joint-space inertia matrix M(q).

#include <dwmpc/model/robot_data.hpp>

namespace dwmpc {

/// M(q) (nv x nv, symmetric, full) into data.M.
const MatX& crba(const RobotModel& model, RobotData& data, const VecX& q);

namespace detail {
/// The composite-inertia pass of crba; requires forwardKinematics(q) on data.
void crbaPass(const RobotModel& model, RobotData& data);
}  // namespace detail

}  // namespace dwmpc
