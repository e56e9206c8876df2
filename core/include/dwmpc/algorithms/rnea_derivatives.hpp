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
/// Requires forwardKinematics(q, v) and rneaPass(v, a, contacts) on data. Without
/// with_position only the column of dtau_dv is written.
void rneaDerivativeColumn(const RobotModel& model, RobotData& data, int k,
                          const std::vector<int>& contact_frames, const VecX& lambda,
                          bool with_position = true);

/// Column k (3, 4 or 5) of dtau_dq for a floating base's rotation, without a sweep over the
/// tree: rotating the whole robot together with gravity and the contact forces changes no
/// joint torque and rotates the base force, so the column is what turning those world-fixed
/// inputs back does, -M[:, 0:3] (n x (a_lin - g)) + sum_c Jc^T (n x lambda_c), plus
/// n x tau_lin on the base force rows (n: the rotation's world axis; the world linear
/// velocity is a Galilean boost and adds nothing). Requires crbaPass (data.M) and
/// rneaPass(v, a, contacts) (data.tau) at q, and the contacts' Jacobian Jc there.
void baseRotationPositionColumn(RobotData& data, int k, const VecX& a, const MatX& Jc, const VecX& lambda);
}  // namespace detail

}  // namespace dwmpc
