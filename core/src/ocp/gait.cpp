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

double cyclePhase(const GaitSettings& gait, int c, double t) {
  const double x = t * gait.step_frequency + phaseOffset(gait, c);
  return x - std::floor(x);
}

}  // namespace

ReferenceStart referenceStartAt(const RobotModel& model, const std::vector<int>& contact_frames,
                                const VecX& q, double time) {
  RobotData data(model);
  forwardKinematics(model, data, q);
  ReferenceStart s;
  s.time = time;
  s.base_position = q.head<3>();
  const Mat3 R = Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  s.yaw = std::atan2(R(1, 0), R(0, 0));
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

bool inStance(const GaitSettings& gait, int c, double t) {
  if (gait.duty_factor >= 1.0 || gait.step_frequency <= 0.0) return true;
  return cyclePhase(gait, c, t) < gait.duty_factor;
}

std::vector<NodeReference> gaitReferences(const GaitSettings& gait, const MotionCommand& command,
                                          const ReferenceStart& start, const VecX& nominal_joints,
                                          const std::vector<double>& dt) {
  const int N = static_cast<int>(dt.size());
  const int nc = static_cast<int>(start.nominal_feet.size());
  const double period = gait.step_frequency > 0 ? 1.0 / gait.step_frequency : 0.0;
  const double t_stance = gait.duty_factor * period, t_swing = (1.0 - gait.duty_factor) * period;
  auto base_at = [&](double t) {
    Vec3 p = start.base_position + command.base_velocity * (t - start.time);
    p.z() = command.base_height;
    return p;
  };
  auto yaw_at = [&](double t) { return start.yaw + command.yaw_rate * (t - start.time); };
  auto foot_at = [&](int c, double t) {  // nominal foothold under the hip at time t
    const Eigen::AngleAxisd yaw(yaw_at(t), Vec3::UnitZ());
    Vec3 p = base_at(t) + yaw * start.nominal_feet[c];
    p.z() = start.ground_height;
    return p;
  };

  std::vector<NodeReference> refs(N + 1);
  double t = start.time;
  for (int k = 0; k <= N; ++k) {
    NodeReference& r = refs[k];
    r.base_position = base_at(t);
    r.base_orientation = Quat(Eigen::AngleAxisd(yaw_at(t), Vec3::UnitZ()));
    r.base_linear_velocity = command.base_velocity;
    r.base_angular_velocity = Vec3(0, 0, command.yaw_rate);
    r.joint_positions = nominal_joints;
    r.stance.resize(nc);
    r.foot_positions.resize(nc);
    for (int c = 0; c < nc; ++c) {
      const bool stance = inStance(gait, c, t);
      r.stance[c] = stance;
      if (stance || t_swing <= 0.0) {
        r.foot_positions[c] = foot_at(c, t);
        r.foot_positions[c].z() = start.ground_height;
        continue;
      }
      // Swing: from lift-off to touchdown, Raibert offset of half a stance ahead.
      const double s = (cyclePhase(gait, c, t) - gait.duty_factor) / (1.0 - gait.duty_factor);
      const double t_lift = t - s * t_swing, t_touch = t_lift + t_swing;
      const Vec3 half_stance = command.base_velocity * (0.5 * t_stance);
      const Vec3 lift = foot_at(c, t_lift) - half_stance, touch = foot_at(c, t_touch) + half_stance;
      Vec3 p = (1.0 - s) * lift + s * touch;
      p.z() = start.ground_height + gait.step_height * std::sin(M_PI * s);
      r.foot_positions[c] = p;
    }
    if (k < N) t += dt[k];
  }
  return refs;
}

}  // namespace dwmpc
