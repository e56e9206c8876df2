#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/ocp/gait.hpp>

namespace dwmpc {

namespace {

double phaseOffset(const GaitSettings& gait, int c) {
  if (!gait.phase_offsets.empty()) return gait.phase_offsets.at(c);
  static const double trot[4] = {0.0, 0.5, 0.5, 0.0};  // FL FR RL RR
  return trot[c % 4];
}

bool isLiftedContact(const StandUpSettings& s, int c) {
  return std::find(s.lifted.begin(), s.lifted.end(), c) != s.lifted.end();
}

/// The gait one contact follows at one time: the problem's, or, once the stand-up walks,
/// the standing feet's walking gait (phase offsets alternating unless given), its time
/// counted from the walk's start. Plain numbers: evaluated per contact and node every tick.
struct FootGait {
  double duty_factor, step_frequency, step_height, phase_offset, time;
  double phase() const {
    const double x = time * step_frequency + phase_offset;
    return x - std::floor(x);
  }
  double period() const { return step_frequency > 0 ? 1.0 / step_frequency : 0.0; }
};

FootGait footGaitAt(const GaitSettings& gait, int c, double t) {
  const StandUpSettings& s = gait.stand_up;
  if (!s.enabled || t < s.walk_start || isLiftedContact(s, c))
    return {gait.duty_factor, gait.step_frequency, gait.step_height, phaseOffset(gait, c), t};
  double offset = 0.0;
  if (!s.walk_phase_offsets.empty()) {
    offset = s.walk_phase_offsets.at(c);
  } else {
    int rank = 0;  // among the standing feet
    for (int i = 0; i < c; ++i) rank += !isLiftedContact(s, i);
    offset = 0.5 * (rank % 2);
  }
  return {s.walk_duty_factor, s.walk_step_frequency, s.walk_step_height, offset, t - s.walk_start};
}

/// The upright stand-up phase: after the pitch step.
bool upright(const GaitSettings& gait, double t) { return gait.stand_up.enabled && t >= gait.stand_up.start; }

}  // namespace

ReferenceStart referenceStartAt(const RobotModel& model, const std::vector<int>& contact_frames,
                                const VecX& q, double time) {
  RobotData data(model);
  forwardKinematics(model, data, q);
  ReferenceStart s;
  s.time = time;
  s.base_position = q.head<3>();
  const Mat3 R = Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  s.yaw = headingOf(R);
  const Eigen::AngleAxisd unyaw(-s.yaw, Vec3::UnitZ());
  s.ground_height = 0.0;
  for (int f : contact_frames) {
    const Vec3 p = framePlacement(model, data, f).p;
    s.nominal_feet.push_back(unyaw * (p - s.base_position));
    s.ground_height += p.z() / contact_frames.size();
  }
  return s;
}

VecX standingConfiguration(const RobotModel& model, const std::vector<int>& contact_frames,
                           const VecX& joints, double ground_height) {
  VecX q = model.neutral();
  q.tail(model.nj) = joints;
  RobotData data(model);
  forwardKinematics(model, data, q);
  double lowest = 1e9;
  for (int f : contact_frames) lowest = std::min(lowest, framePlacement(model, data, f).p.z());
  q[2] = ground_height - lowest;
  return q;
}

bool isLifted(const GaitSettings& gait, int c, double t) {
  return upright(gait, t) && t >= liftOffTime(gait.stand_up) && isLiftedContact(gait.stand_up, c);
}

namespace {
/// Stance of contact c at time t, g = footGaitAt(gait, c, t).
bool stanceIn(const GaitSettings& gait, int c, double t, const FootGait& g) {
  if (isLifted(gait, c, t)) return false;
  if (upright(gait, t) && t < gait.stand_up.walk_start) return true;  // rising on the standing feet
  if (g.duty_factor >= 1.0 || g.step_frequency <= 0.0) return true;
  return g.phase() < g.duty_factor;
}
}  // namespace

bool inStance(const GaitSettings& gait, int c, double t) {
  return stanceIn(gait, c, t, footGaitAt(gait, c, t));
}

std::vector<NodeReference> gaitReferences(const GaitSettings& gait, const MotionCommand& command,
                                          const ReferenceStart& start, const VecX& nominal_joints,
                                          const std::vector<double>& dt) {
  std::vector<NodeReference> refs;
  gaitReferences(gait, command, start, nominal_joints, dt, refs);
  return refs;
}

namespace {

/// The reference curves of one tick, as functions of time: the base's position, yaw and
/// velocity from the command (zero until the motion starts, then ramped), its height and
/// pitch from the stand-up schedule, and the nominal footholds under the hips.
class ReferenceCurves {
 public:
  ReferenceCurves(const GaitSettings& gait, const MotionCommand& command, const ReferenceStart& start)
      : gait_(gait), su_(gait.stand_up), command_(command), start_(start) {
    // Upright, the standing feet go under their hips as the trunk pitches about them, and
    // the base rises by the hips' lever (nose-up pitch p moves a hip at x to x cos p, height
    // -x sin p). Before the walk, the stand-up commands no velocity.
    int standing = 0;
    for (int c = 0; c < static_cast<int>(start.nominal_feet.size()); ++c)
      if (!isLiftedContact(su_, c)) {
        lever_ += -start.nominal_feet[c].x();
        ++standing;
      }
    if (standing) lever_ /= standing;
    moving_from_ = su_.enabled ? su_.walk_start : 0.0;
  }

  double pitch(double t) const { return standUpPitch(su_, t); }
  Vec3 velocity(double t) const { return ramp(t) * command_.base_velocity; }
  /// The share of the stand-up's posture change at t (the pitch reference's, a step or its ramp).
  double rise(double t) const { return su_.pitch != 0.0 ? pitch(t) / su_.pitch : 0.0; }
  double yaw(double t) const { return start_.yaw + command_.yaw_rate * (t - start_.time); }
  Vec3 base(double t) const {
    Vec3 p = start_.base_position + command_.base_velocity * (travelled(t) - travelled(start_.time));
    p.z() = height(t);
    return p;
  }
  /// Contact c's nominal foothold under its hip at time t.
  Vec3 foot(int c, double t) const {
    const Eigen::AngleAxisd turn(yaw(t), Vec3::UnitZ());
    Vec3 offset = start_.nominal_feet[c];
    if (upright(gait_, t)) offset.x() *= std::cos(pitch(t));
    Vec3 p = base(t) + turn * offset;
    p.z() = start_.ground_height;
    return p;
  }

 private:
  /// The share of the commanded velocity at t, and its integral from the start of the motion.
  double ramp(double t) const {
    const double T = command_.ramp_time;
    return t < moving_from_ ? 0.0 : T > 0.0 ? std::min(1.0, (t - moving_from_) / T) : 1.0;
  }
  double travelled(double t) const {
    const double T = command_.ramp_time;
    const double s = std::max(0.0, t - moving_from_);
    return T > 0.0 && s < T ? 0.5 * s * s / T : s - 0.5 * T * (T > 0.0);
  }
  double height(double t) const {
    if (!upright(gait_, t)) return command_.base_height;
    const double upright_height = su_.upright_base_height > 0
                                      ? su_.upright_base_height
                                      : command_.base_height + lever_ * std::sin(su_.pitch);
    return command_.base_height + rise(t) * (upright_height - command_.base_height);
  }

  const GaitSettings& gait_;
  const StandUpSettings& su_;
  const MotionCommand& command_;
  const ReferenceStart& start_;
  double lever_ = 0.0, moving_from_ = 0.0;
};

/// Contact c's foot target at time t: its foothold in stance (or lifted), else its swing
/// from lift-off to touchdown, with a Raibert offset of half a stance ahead.
Vec3 footTarget(const GaitSettings& gait, const ReferenceCurves& curves, const ReferenceStart& start, int c,
                double t, bool stance, bool lifted) {
  const FootGait g = footGaitAt(gait, c, t);
  const double t_stance = g.duty_factor * g.period(), t_swing = (1.0 - g.duty_factor) * g.period();
  if (stance || lifted || t_swing <= 0.0) return curves.foot(c, t);
  const double s = (g.phase() - g.duty_factor) / (1.0 - g.duty_factor);
  const double t_lift = t - s * t_swing, t_touch = t_lift + t_swing;
  const Vec3 half_stance = curves.velocity(t) * (0.5 * t_stance);
  const Vec3 lift = curves.foot(c, t_lift) - half_stance, touch = curves.foot(c, t_touch) + half_stance;
  const double blend = s * s * (3.0 - 2.0 * s);
  Vec3 p = (1.0 - blend) * lift + blend * touch;
  p.z() = start.ground_height + g.step_height * std::pow(std::sin(M_PI * s), 2);
  return p;
}

}  // namespace

void gaitReferences(const GaitSettings& gait, const MotionCommand& command, const ReferenceStart& start,
                    const VecX& nominal_joints, const std::vector<double>& dt,
                    std::vector<NodeReference>& refs) {
  const int N = static_cast<int>(dt.size());
  const int nc = static_cast<int>(start.nominal_feet.size());
  const StandUpSettings& su = gait.stand_up;
  const ReferenceCurves curves(gait, command, start);
  refs.resize(N + 1);
  double t = start.time;
  for (int k = 0; k <= N; ++k) {
    NodeReference& r = refs[k];
    r.track_end_effector = false;  // setEndEffectorReferences sets it where a path is tracked
    r.end_effector_position.setZero();
    r.base_position = curves.base(t);
    r.base_orientation = Quat(Eigen::AngleAxisd(curves.yaw(t), Vec3::UnitZ()) *
                              Eigen::AngleAxisd(-curves.pitch(t), Vec3::UnitY()));
    r.base_linear_velocity = curves.velocity(t);
    r.base_angular_velocity = Vec3(0, 0, command.yaw_rate);
    r.joint_positions = nominal_joints;
    if (upright(gait, t) && su.upright_joints.size())
      r.joint_positions += curves.rise(t) * (su.upright_joints - nominal_joints);
    r.stance.resize(nc);
    r.lifted.assign(nc, false);
    r.foot_positions.resize(nc);
    for (int c = 0; c < nc; ++c) {
      r.stance[c] = stanceIn(gait, c, t, footGaitAt(gait, c, t));
      r.lifted[c] = isLifted(gait, c, t);
      r.foot_positions[c] = footTarget(gait, curves, start, c, t, r.stance[c], r.lifted[c]);
    }
    if (k < N) t += dt[k];
  }
}

}  // namespace dwmpc
