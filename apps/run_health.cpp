#include "run_health.hpp"

#include <algorithm>
#include <cstdio>

#include "text_format.hpp"

namespace dwmpc::app {

JointHealthMonitor::JointHealthMonitor(const RobotModel& model, const VecX& tau_lower, const VecX& tau_upper,
                                       double h)
    : lower_(tau_lower), upper_(tau_upper), h_(h) {
  const auto nj = static_cast<std::size_t>(model.nj);
  joints_.resize(nj);
  step_threshold_.resize(model.nj);
  tick_threshold_.resize(model.nj);
  for (int j = 0; j < model.nj; ++j) {
    JointHealth& jh = joints_[static_cast<std::size_t>(j)];
    jh.name = model.bodies[j + 1].joint_name;
    jh.torque_limit = std::max(std::abs(tau_lower[j]), std::abs(tau_upper[j]));
    jh.velocity_limit = model.bodies[j + 1].velocity < 1e19 ? model.bodies[j + 1].velocity : INFINITY;
    // A step of 1 % of the motor's range counts, a jump at a tick of kTickJumpShare of it;
    // for a motor without a range, as if it were 1 Nm.
    const double range = std::isfinite(jh.torque_limit) ? jh.torque_limit : 1.0;
    step_threshold_[j] = 0.01 * range;
    tick_threshold_[j] = HealthLimits::kTickJumpShare * range;
  }
  at_limit_.assign(nj, 0);
  reversals_.assign(nj, 0);
  last_sign_.assign(nj, 0);
  before_last_sign_.assign(nj, 0);
  tick_sign_.assign(nj, 0);
  tick_run_.assign(nj, 0);
}

void JointHealthMonitor::sample(double t, const VecX& tau_commanded, const VecX& tau_applied, const VecX& dq,
                                bool new_plan) {
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    JointHealth& jh = joints_[j];
    at_limit_[j] += tau_commanded[i] >= upper_[i] || tau_commanded[i] <= lower_[i];
    jh.max_commanded = std::max(jh.max_commanded, std::abs(tau_commanded[i]));
    jh.max_velocity_overrun = std::max(jh.max_velocity_overrun, std::abs(dq[i]) - jh.velocity_limit);
    if (samples_ > 0) {  // three significant steps, alternating: an oscillation at the physics rate
      const double step = tau_applied[i] - last_applied_[i];
      const int sign = std::abs(step) <= step_threshold_[i] ? 0 : step > 0 ? 1 : -1;
      reversals_[j] += sign != 0 && sign == -last_sign_[j] && last_sign_[j] == -before_last_sign_[j];
      before_last_sign_[j] = last_sign_[j];
      last_sign_[j] = sign;
    }
    if (new_plan && samples_ > 0) tickJump(j, t, tau_commanded[i] - last_commanded_[i]);
  }
  last_applied_ = tau_applied;
  last_commanded_ = tau_commanded;
  ++samples_;
}

void JointHealthMonitor::tickJump(std::size_t j, double t, double jump) {
  const int sign = std::abs(jump) <= tick_threshold_[static_cast<Eigen::Index>(j)] ? 0 : jump > 0 ? 1 : -1;
  tick_run_[j] = sign == 0 ? 0 : sign == -tick_sign_[j] ? tick_run_[j] + 1 : 1;
  tick_sign_[j] = sign;
  JointHealth& jh = joints_[j];
  if (tick_run_[j] > jh.alternating_ticks) {
    jh.alternating_ticks = tick_run_[j];
    jh.alternating_at = t;
  }
}

std::vector<JointHealth> JointHealthMonitor::joints() const {
  std::vector<JointHealth> out = joints_;
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j].at_limit_share = samples_ ? static_cast<double>(at_limit_[j]) / samples_ : 0.0;
    out[j].reversals_per_second = samples_ ? reversals_[j] / (samples_ * h_) : 0.0;
  }
  return out;
}

std::vector<std::string> jointProblems(const std::vector<JointHealth>& joints) {
  std::vector<std::string> out;
  for (const JointHealth& j : joints) {
    if (j.at_limit_share > HealthLimits::kMaxAtLimitShare)
      out.push_back(
          j.name +
          formatText(" at its torque limit (%.0f Nm) in %.1f %% of samples (commanded up to %.0f Nm)",
                     j.torque_limit, 100.0 * j.at_limit_share, j.max_commanded));
    if (j.max_velocity_overrun > 0.0)
      out.push_back(j.name + formatText(" %.2f rad/s past its velocity limit (%.2f rad/s)",
                                        j.max_velocity_overrun, j.velocity_limit));
    if (j.reversals_per_second > HealthLimits::kMaxReversalsPerSecond)
      out.push_back(j.name + formatText(" chatters: its torque turns back %.0f times per second",
                                        j.reversals_per_second));
    if (j.alternating_ticks > HealthLimits::kMaxAlternatingTicks)
      out.push_back(j.name +
                    formatText(" flips from tick to tick: its torque jumped with alternating sign at %d "
                               "consecutive MPC ticks (until %.2f s)",
                               j.alternating_ticks, j.alternating_at));
  }
  return out;
}

HealthVerdict judgeHealth(const std::vector<JointHealth>& joints, const RunFacts& f) {
  std::vector<std::string> problems;
  if (f.fell) problems.push_back(formatText("ended at %.2f s", f.fell_at) + ": " + f.fall_reason);
  if (!f.fell && f.end_tilt > HealthLimits::kMaxEndTilt)
    problems.push_back(
        formatText("the base ended %.2f rad from its planned attitude (in the last %.0f s; at most %.2f)",
                   f.end_tilt, HealthLimits::kQuietTail, HealthLimits::kMaxEndTilt));
  for (std::string& p : jointProblems(joints)) problems.push_back(std::move(p));
  if (f.failed_ticks > 0)
    problems.push_back(std::to_string(f.failed_ticks) + " failed solver ticks" +
                       (f.failed_in_quiet_tail ? " (failing in the run's last second)" : ""));
  if (f.consensus && !(f.residual_median <= HealthLimits::kMaxResidualMedian))
    problems.push_back(formatText("consensus residual median %.3f (at most %.3f: the subsystems disagree)",
                                  f.residual_median, HealthLimits::kMaxResidualMedian));
  HealthVerdict v;
  v.healthy = problems.empty();
  for (const std::string& p : problems) v.problems += (v.problems.empty() ? "" : "; ") + p;
  const double late = f.ticks ? static_cast<double>(f.deadline_misses) / f.ticks : 0.0;
  v.on_time = late <= HealthLimits::kMaxLateShare;
  if (!v.on_time)
    v.lateness = formatText("%.1f %% of ticks past the deadline (at most %.0f %%)", 100.0 * late,
                            100.0 * HealthLimits::kMaxLateShare);
  return v;
}

}  // namespace dwmpc::app
