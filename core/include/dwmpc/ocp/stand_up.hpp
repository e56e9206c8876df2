#pragma once
// The biped stand-up manoeuvre (paper, agility demos): at `start` the base pitch reference
// steps nose-up by `pitch`; at `lift_off` the lifted feet leave the ground for good (no
// force, no swing target), the remaining feet stand under the raised trunk; from
// `walk_start` they step with their own gait and the commanded velocity applies. Before
// `start` the robot follows the problem's gait. (The hind feet alone cannot pitch a level
// trunk up: with the centre of mass ahead of them, friction cannot supply the moment; the
// front feet must push first.)

#include <algorithm>
#include <cmath>
#include <dwmpc/model/robot_model.hpp>
#include <vector>

namespace dwmpc {

struct StandUpSettings {
  bool enabled = false;
  double start = 0.5;                      // [s] the pitch step
  double pitch = 1.5707963267948966;       // [rad] nose-up step of the base pitch reference
  double rise_time = 0.0;                  // [s] 0: a step; else a smooth ramp over this time
  std::vector<int> lifted;                 // contact indices (into the problem's contacts)
  double lift_off = -1.0;                  // [s] when the lifted feet leave the ground (< start: at start);
                                           // later, they push the trunk up first
  double walk_start = 2.0;                 // [s] the standing feet start stepping
  double walk_duty_factor = 0.6;           // of the standing feet's gait
  double walk_step_frequency = 2.0;        // [Hz]
  double walk_step_height = 0.06;          // [m]
  std::vector<double> walk_phase_offsets;  // per contact (lifted ones ignored); empty: alternate
  VecX upright_joints;                     // joint posture reference once upright (empty: nominal)
  double upright_base_height = 0.0;        // [m] base height reference once upright (0: derived)
};

/// When the lifted feet leave the ground.
inline double liftOffTime(const StandUpSettings& s) { return std::max(s.start, s.lift_off); }

/// Base pitch reference (nose-up positive) at time t: a step at `start`, or a smooth
/// (cubic) ramp over rise_time from there.
inline double standUpPitch(const StandUpSettings& s, double t) {
  if (!s.enabled || t < s.start) return 0.0;
  if (s.rise_time <= 0.0 || t >= s.start + s.rise_time) return s.pitch;
  const double x = (t - s.start) / s.rise_time;
  return s.pitch * x * x * (3.0 - 2.0 * x);
}

/// Nose-up pitch of a base orientation: the angle of the base's x axis above the horizon.
inline double noseUpPitch(const Mat3& R) { return std::asin(std::clamp(R(2, 0), -1.0, 1.0)); }

/// Heading (yaw) of a base orientation that stays defined when the base stands upright:
/// the yaw of the x axis, or near vertical that of the -z axis (for a nose-up base, the
/// belly faces forward), roll taken as zero there.
inline double headingOf(const Mat3& R) {
  if (std::hypot(R(0, 0), R(1, 0)) > 0.3) return std::atan2(R(1, 0), R(0, 0));
  const double sign = R(2, 0) > 0 ? -1.0 : 1.0;  // nose-up: -z forward; nose-down: +z forward
  return std::atan2(sign * R(1, 2), sign * R(0, 2));
}

}  // namespace dwmpc
