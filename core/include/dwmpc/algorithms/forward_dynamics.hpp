#pragma once
// Forward dynamics a = M(q)^-1 (S tau + Jc^T lambda - b(q, v)).

#include <dwmpc/model/robot_data.hpp>

namespace dwmpc {

/// Joint accelerations (nv) into data.ddq; tau has one entry per moving joint (nj).
/// Leaves data.M factorised in data.M_llt.
const VecX& forwardDynamics(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v,
                            const VecX& tau, const std::vector<int>& contact_frames = {},
                            const VecX& lambda = VecX());

}  // namespace dwmpc
