#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/subsystems/mpc_controller.hpp>

namespace dwmpc {

MpcController::MpcController(const RobotModel& model, ConsensusEngine& engine, GaitSettings gait,
                             MotionCommand command, VecX nominal_joints, ReferenceStart nominal,
                             std::vector<double> dt, int iterations_per_tick)
    : model_(model),
      engine_(engine),
      gait_(std::move(gait)),
      motion_(command),
      nominal_joints_(std::move(nominal_joints)),
      nominal_(std::move(nominal)),
      dt_(std::move(dt)),
      iterations_per_tick_(std::max(1, iterations_per_tick)),
      contacts_(engine.subsystems().front().problem->contactFrames()),
      data_(model) {}

void MpcController::prepare(double t, const VecX& q, const VecX& v) {
  // References restart at the measured base position and yaw: the MPC tracks the
  // commanded velocity, not a position it fell behind.
  ReferenceStart& start = start_;  // kept: the copy reuses the feet's storage
  start = nominal_;
  start.time = t;
  start.base_position = q.head<3>();
  const Mat3 R = Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  start.yaw = headingOf(R);  // defined upright too (stand-up)
  forwardKinematics(model_, data_, q);
  if (holdsPosition()) start.base_position.head<2>() = baseOverStanceFeet(t, start.yaw);
  std::vector<NodeReference>& refs = references_;  // kept: rebuilt in place every tick
  gaitReferences(gait_, motion_, start, nominal_joints_, dt_, refs);
  // A foot standing now stays where it stands until it lifts off: the height constraint of
  // its stance takes the measured height, not the nominal ground. (A simulated contact sinks
  // a little; with the nominal height and the no-slip bound the first nodes are infeasible.)
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (!refs[0].stance[c]) continue;
    const double z = framePlacement(model_, data_, contacts_[c]).p.z();
    for (std::size_t k = 0; k < refs.size() && refs[k].stance[c]; ++k) refs[k].foot_positions[c].z() = z;
  }
  if (tracks_ee_) setEndEffectorReferences(ee_path_, ee_origin_, t, dt_, refs);
  engine_.setReferences(refs);
  engine_.setInitialState(q, v);
}

bool MpcController::holdsPosition() const {
  return motion_.base_velocity.head<2>().isZero() && motion_.yaw_rate == 0.0 && !gait_.stand_up.enabled;
}

Eigen::Vector2d MpcController::baseOverStanceFeet(double t, double yaw) const {
  // Where the nominal pose puts the base over the feet standing now (data_ at the measured q).
  const Eigen::Rotation2Dd turn(yaw);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int standing = 0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (!inStance(gait_, static_cast<int>(c), t)) continue;
    const Eigen::Vector2d foot = framePlacement(model_, data_, contacts_[c]).p.head<2>();
    sum += foot - turn * nominal_.nominal_feet[c].head<2>();
    ++standing;
  }
  return standing ? Eigen::Vector2d(sum / standing) : Eigen::Vector2d(start_.base_position.head<2>());
}

void MpcController::extractCommand(int k) {
  const OcpTrajectory& w = engine_.trajectory();
  const int nj = model_.nj;
  command_node_ = k;
  command_.tau_ff = w.tau[k];
  command_.q_des = w.q[k + 1].tail(nj);
  command_.v_des = w.v[k + 1].tail(nj);
}

const MpcCommand& MpcController::commandAt(double t) {
  double elapsed = t - last_time_;
  int k = 0;
  while (k + 1 < static_cast<int>(dt_.size()) && elapsed >= dt_[k] - 1e-9) elapsed -= dt_[k++];
  if (k != command_node_ || reference_ == JointReference::Interpolated) extractCommand(k);
  if (reference_ == JointReference::Interpolated) {
    const OcpTrajectory& w = engine_.trajectory();
    const int nj = model_.nj;
    const double s = std::clamp(elapsed / dt_[k], 0.0, 1.0);
    command_.q_des = (1.0 - s) * w.q[k].tail(nj) + s * w.q[k + 1].tail(nj);
    command_.v_des = (1.0 - s) * w.v[k].tail(nj) + s * w.v[k + 1].tail(nj);
  }
  return command_;
}

ConsensusReport MpcController::start(const VecX& q, const VecX& v, const OcpTrajectory& guess,
                                     int iterations) {
  prepare(0.0, q, v);
  OcpTrajectory w = guess;
  w.q[0] = q;
  w.v[0] = v;
  engine_.setTrajectory(w);
  ConsensusReport total;
  for (int i = 0; i < iterations; ++i) {
    ConsensusReport r = engine_.iterate();
    total.history.push_back(r.history.front());
    total.status = r.status;
    total.iterations = i + 1;
    if (r.status == ConsensusStatus::SubsystemFailed) {
      total.failed_subsystem = r.failed_subsystem;
      total.failure = r.failure;
      break;
    }
  }
  last_time_ = 0.0;
  carried_ = 0.0;
  extractCommand(0);
  return total;
}

const MpcTick& MpcController::update(double t, const VecX& q, const VecX& v) {
  // Shift by the whole nodes that elapsed since the last tick (node intervals from the front).
  carried_ += t - last_time_;
  last_time_ = t;
  for (std::size_t k = 0; k < dt_.size() && carried_ >= dt_[0] - 1e-9; ++k) {
    engine_.shift();
    carried_ -= dt_[0];
  }
  prepare(t, q, v);
  // Into the kept tick and report: a tick allocates nothing once warm.
  MpcTick& tick = tick_;
  tick.status = ConsensusStatus::IterationTaken;
  tick.failure.clear();
  tick.slowest_seconds = tick.wall_seconds = tick.exchange_seconds = tick.residual = tick.violation = 0.0;
  tick.force_residual = 0.0;
  tick.subsystem_seconds.clear();
  for (int i = 0; i < iterations_per_tick_; ++i) {
    engine_.iterate(report_);
    const ConsensusReport& r = report_;
    const ConsensusIteration& rec = r.history.front();
    tick.slowest_seconds += rec.slowest_seconds;
    tick.wall_seconds += rec.wall_seconds;
    tick.exchange_seconds += rec.exchange_seconds;
    tick.subsystem_seconds.resize(rec.subsystem_seconds.size(), 0.0);
    for (std::size_t j = 0; j < rec.subsystem_seconds.size(); ++j)
      tick.subsystem_seconds[j] += rec.subsystem_seconds[j];
    tick.residual = rec.residual;
    tick.node_residual = rec.node_residual;
    tick.force_residual = rec.force_residual;
    tick.status = r.status;
    tick.violation = rec.worstViolation();
    if (r.status == ConsensusStatus::SubsystemFailed) {
      tick.failure = r.failure;
      break;
    }
  }
  extractCommand(0);
  return tick;
}

}  // namespace dwmpc
