#pragma once
// Recursive Newton-Euler: inverse dynamics tau = M(q) a + b(q, v) - Jc(q)^T lambda,
// where lambda stacks world-frame point forces at the contact frames.

#include <dwmpc/model/robot_data.hpp>

namespace dwmpc {

/// Generalised forces (nv) that produce acceleration a at (q, v) under the contact forces.
const VecX& rnea(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v, const VecX& a,
                 const std::vector<int>& contact_frames = {}, const VecX& lambda = VecX());

/// Bias b(q, v): Coriolis, centrifugal and gravity forces (rnea with a = 0, no contacts).
const VecX& bias(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v);

namespace detail {
/// The dynamics pass of rnea; requires forwardKinematics(q, v) on data.
void rneaPass(const RobotModel& model, RobotData& data, const VecX& v, const VecX& a,
              const std::vector<int>& contact_frames, const VecX& lambda);
}  // namespace detail

}  // namespace dwmpc
