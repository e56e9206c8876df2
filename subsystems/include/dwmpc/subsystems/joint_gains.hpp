#pragma once
// The joint-level loop of the closed loop, tau = tau_ff + kp (q_des - q) + kd (v_des - v),
// run at the physics step: gains per joint derived from the robot (each joint's reflected
// inertia, a bandwidth and a damping ratio), overrides per joint or prefix, and the check
// that the loop is stable at the physics step.

#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <string>
#include <vector>

namespace dwmpc {

struct JointGains {
  VecX kp, kd;                       // per joint, dwmpc order
  VecX inertia;                      // [kg m^2] each joint's reflected inertia
  std::vector<bool> kp_set, kd_set;  // given by an override (not derived)
};

/// Per joint, 1 / (M^-1)_jj: the inertia the joint sees with every other coordinate free
/// (floating base included), the smallest it sees with the others held by any gains.
VecX reflectedInertia(const MatX& mass_matrix, int nbase_v);

/// kp = I w^2 and kd = 2 zeta I w per joint (I its reflected inertia, w the bandwidth),
/// then the overrides. Throws ConfigError naming the key of an override that matches no
/// joint, with the closest names.
JointGains jointGains(const RobotModel& model, const MatX& mass_matrix, const LowLevelSettings& settings);

/// The joint-level law into tau (nj): tau_ff + kp (q_des - q_j) + kd (v_des - v_j), with q_j
/// and v_j the joint part of the measured q (nq) and v (nv). One compiled expression for
/// every loop (command line and Python), so that they round alike.
void jointTorques(const JointGains& gains, const VecX& tau_ff, const VecX& q_des, const VecX& v_des,
                  const VecX& q, const VecX& v, VecX& tau);

/// Whether the PD loop is stable at the physics step h (semi-implicit Euler, as MuJoCo's
/// default integrator, with the torques computed from the state before the step). Per
/// joint with its reflected inertia I: stable iff h kd / I < 2 and
/// h^2 kp / I + 2 h kd / I < 4; then the coupled loop of the whole robot (the spectral
/// radius of its step map). Empty when stable, else a message naming the joint.
std::string unstableGains(const RobotModel& model, const MatX& mass_matrix, const JointGains& gains,
                          double h);

/// The spectral radius of the coupled joint-level loop's step map (floating base free,
/// no contact); the base's own coordinates contribute 1.
double jointLoopSpectralRadius(const MatX& mass_matrix, int nbase_v, const VecX& kp, const VecX& kd, double h,
                               VecX* unstable_mode = nullptr);

}  // namespace dwmpc
