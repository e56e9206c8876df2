#pragma once
// The health of a closed-loop run, what a controls engineer looks at before "it did not
// fall": per joint, how often its motor clipped the command, how far it ran past its
// velocity limit, and whether its torque chatters; failed solves; the consensus residual;
// and, apart, whether the MPC kept its real-time deadline on this machine.
#include <cmath>
#include <dwmpc/model/robot_model.hpp>
#include <string>
#include <vector>

namespace dwmpc::app {

/// The verdict's thresholds.
struct HealthLimits {
  static constexpr double kMaxAtLimitShare = 0.02;  // of physics samples at the torque limit
  // Physics steps per second that close an alternation of three steps of the applied torque
  // (up, down, up or the reverse, each over 1 % of its limit): a limit cycle at the physics
  // rate gives one per step (1000/s at 1 ms); the MPC's plan updates (a jump, then a
  // recovery, after small steps) and contacts give next to none.
  static constexpr double kMaxReversalsPerSecond = 50;
  // Consecutive MPC ticks at which the commanded torque jumps (by over 5 % of its limit)
  // with alternating sign: the plan flips from tick to tick, a limit cycle of the iteration
  // at half the MPC rate that the physics-rate count above does not see. The shipped
  // scenarios' 10-seed suites reach 6; a flipping plan keeps it up for tens to a hundred.
  static constexpr int kMaxAlternatingTicks = 10;
  static constexpr double kTickJumpShare = 0.05;      // of the torque limit: a jump that counts
  static constexpr double kMaxResidualMedian = 0.02;  // the trot's consensus quality
  // [rad] The base's up axis away from the planned one at a tick in the run's last
  // kQuietTail seconds: a plan that has lost the robot's attitude. Every healthy run of the
  // shipped and the humanoid's scenarios ends within 0.12 rad; a standing Talos drifting to
  // a fall passes 0.3 rad.
  static constexpr double kMaxEndTilt = 0.2;
  static constexpr double kMaxLateShare = 0.01;  // of ticks past the deadline
  static constexpr double kQuietTail = 1.0;      // [s] at the end of a run with no failed tick
};

struct JointHealth {
  std::string name;
  double torque_limit = INFINITY;     // [Nm] the motor's bound (the larger side)
  double at_limit_share = 0.0;        // of physics samples whose command the motor clipped
  double max_commanded = 0.0;         // [Nm] largest |commanded torque|
  double velocity_limit = INFINITY;   // [rad/s] the URDF's
  double max_velocity_overrun = 0.0;  // [rad/s] largest |dq| - limit, 0 when never over
  double reversals_per_second = 0.0;  // chatter: see kMaxReversalsPerSecond
  int alternating_ticks = 0;          // longest tick-to-tick flip [ticks]: see kMaxAlternatingTicks
  double alternating_at = 0.0;        // [s] where that run ended
};

/// Accumulates JointHealth over the physics samples of a run.
class JointHealthMonitor {
 public:
  JointHealthMonitor(const RobotModel& model, const VecX& tau_lower, const VecX& tau_upper, double h);
  /// One physics sample at time t; new_plan: the MPC's plan changed at this sample.
  void sample(double t, const VecX& tau_commanded, const VecX& tau_applied, const VecX& joint_velocity,
              bool new_plan);
  std::vector<JointHealth> joints() const;

 private:
  void tickJump(std::size_t j, double t, double jump);
  std::vector<JointHealth> joints_;
  VecX lower_, upper_, step_threshold_, tick_threshold_, last_applied_, last_commanded_;
  std::vector<int> at_limit_, reversals_, last_sign_, before_last_sign_;
  std::vector<int> tick_sign_, tick_run_;  // the last significant jump's sign at a tick; the run's length
  int samples_ = 0;
  double h_;
};

/// What was wrong with a run, or "healthy"; real time judged apart (a machine's property,
/// not the controller's).
struct HealthVerdict {
  bool healthy = true;
  std::string problems;  // "; "-joined, empty when healthy
  bool on_time = true;
  std::string lateness;  // empty when on time
  std::string text() const { return healthy ? "healthy" : "UNHEALTHY: " + problems; }
};

struct RunFacts {  // what the verdict reads besides the joints
  bool fell = false;
  std::string fall_reason;
  double fell_at = -1.0;
  int ticks = 0, failed_ticks = 0, deadline_misses = 0;
  bool failed_in_quiet_tail = false;  // a failed tick in the run's last kQuietTail seconds
  bool consensus = false;             // several subsystems hold the base (a residual to judge)
  double residual_median = NAN;
  double end_tilt = 0.0;  // [rad] ClosedLoopResult's
};

HealthVerdict judgeHealth(const std::vector<JointHealth>& joints, const RunFacts& facts);

/// The joints the verdict faults, one short phrase each ("arm_joint6 at its torque limit in 99.8 % ...").
std::vector<std::string> jointProblems(const std::vector<JointHealth>& joints);

}  // namespace dwmpc::app
