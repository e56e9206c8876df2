#pragma once
// Exact partial derivatives of inverse dynamics tau = ID(q, v, a, lambda) with respect
// to q (tangent space) and v, in the world frame: each column is one sweep over the
// subtree that the coordinate moves, so a subsystem that asks for its own columns
// pays for its own size only (plus the base's columns, which move everything).

#include <dwmpc/model/robot_data.hpp>

namespace dwmpc {

/// Fills the requested columns (all when empty) of data.dtau_dq and data.dtau_dv.
/// Also leaves the rnea pass at (q, v, a, lambda) in data.
void rneaDerivatives(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v, const VecX& a,
                     const std::vector<int>& contact_frames = {}, const VecX& lambda = VecX(),
                     const std::vector<int>& columns = {});

namespace detail {
/// Requires forwardKinematics(q, v) and rneaPass(v, a, contacts) on data.
void rneaDerivativeColumn(const RobotModel& model, RobotData& data, int k,
                          const std::vector<int>& contact_frames, const VecX& lambda);
}  // namespace detail

}  // namespace dwmpc
