#include "closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/mujoco/ground_height_check.hpp>
#include <dwmpc/mujoco/simulator.hpp>
#include <dwmpc/subsystems/measurement_relay.hpp>
#include <dwmpc/subsystems/push_schedule.hpp>
#include <dwmpc/subsystems/scenario_mpc.hpp>
#include <dwmpc/util/strings.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>

#include "scene_pictures.hpp"
#include "solver_setup.hpp"

namespace dwmpc::app {

namespace {

/// Why the robot counts as fallen at this (finite) state, or empty: the trunk below half its
/// nominal height, or tipped over (a stand-up may pitch the nose up to vertical, and 0.5
/// rad past it, but not roll or dive).
std::string fallReason(const VecX& q, double nominal_height, bool stand_up) {
  const Mat3 R = Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  const double pitch = noseUpPitch(R);
  const bool tipped = stand_up ? std::abs(R(2, 1)) > std::sin(1.0) || pitch < -1.0 || R(2, 2) < -std::sin(0.5)
                               : R(2, 2) < std::cos(1.0);
  if (tipped) return "tipped over";
  if (q[2] < 0.5 * nominal_height) return "trunk below half its standing height";
  return "";
}

/// log.csv: per physics step the state, commanded and applied torques, contacts, push
/// and, at MPC ticks, the tick's times, residual and status.
class ClosedLoopLog {
 public:
  ClosedLoopLog(const std::string& path, const RobotModel& model, const std::vector<std::string>& contacts,
                const std::vector<ConsensusSubsystem>& subsystems)
      : model_(model), subsystems_(subsystems.size()) {
    if (path.empty()) return;
    log_.open(path);
    log_ << "time,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz";
    for (const char* prefix : {",q_", ",dq_", ",tau_cmd_", ",tau_"})  // tau_: applied
      for (int j = 0; j < model.nj; ++j) log_ << prefix << model.bodies[j + 1].joint_name;
    for (const auto& c : contacts) log_ << ",contact_" << c;
    log_ << ",push_x,push_y,push_z,mpc_tick,slowest_ms,wall_ms,exchange_ms,residual,force_residual";
    for (const auto& sub : subsystems) log_ << ",solve_ms_" << sub.name;
    log_ << ",status\n";
  }
  bool open() const { return log_.is_open(); }
  /// One physics step; res's last tick figures when solved.
  void row(double t, const VecX& q, const VecX& v, const VecX& tau, const VecX& tau_applied,
           const std::vector<bool>& contacts, const Vec3& push, bool is_tick, bool solved,
           const MpcTick& tick, const ClosedLoopResult& res) {
    const int nj = model_.nj;
    log_ << t;
    // The state to the last bit (a run can be compared or restarted from its log), the rest
    // to six digits.
    log_ << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (int k = 0; k < 7; ++k) log_ << ',' << q[k];
    for (int k = 0; k < 6; ++k) log_ << ',' << v[k];
    for (int j = 0; j < nj; ++j) log_ << ',' << q[7 + j];
    for (int j = 0; j < nj; ++j) log_ << ',' << v[6 + j];
    log_ << std::setprecision(6);
    for (int j = 0; j < nj; ++j) log_ << ',' << tau[j];
    for (int j = 0; j < nj; ++j) log_ << ',' << tau_applied[j];
    for (bool c : contacts) log_ << ',' << c;
    log_ << ',' << push.x() << ',' << push.y() << ',' << push.z() << ',' << is_tick << ','
         << (solved ? res.slowest_ms.back() : NAN) << ',' << (solved ? res.wall_ms.back() : NAN) << ','
         << (solved ? res.exchange_ms.back() : NAN) << ',' << (solved ? res.residual.back() : NAN) << ','
         << (solved ? res.force_residual.back() : NAN);
    for (std::size_t j = 0; j < subsystems_; ++j)
      log_ << ',' << (solved && j < tick.subsystem_seconds.size() ? 1e3 * tick.subsystem_seconds[j] : NAN);
    log_ << ','
         << (solved ? csvField(tick.failure.empty() ? std::string(toString(tick.status)) : tick.failure)
                    : std::string())
         << '\n';
  }

 private:
  const RobotModel& model_;
  std::size_t subsystems_;
  std::ofstream log_;
};

/// The angle between the base's measured up axis and the one the tick's reference plans
/// (its first node), kept when it is the run's largest. A floating base only.
void recordTilt(const VecX& q, const NodeReference& reference, double t, ClosedLoopResult& res) {
  const Vec3 up = Quat(q[3], q[4], q[5], q[6]).normalized() * Vec3::UnitZ();
  const Vec3 planned_up = reference.base_orientation.normalized() * Vec3::UnitZ();
  const double tilt = std::acos(std::clamp(up.dot(planned_up), -1.0, 1.0));
  res.tilt.push_back(tilt);
  res.tilt_time.push_back(t);
  if (tilt > res.max_tilt) {
    res.max_tilt = tilt;
    res.max_tilt_at = t;
  }
}

/// An MPC tick's figures into the result.
/// relay_seconds: handing the measurement to the other processes before the tick.
void recordTick(const MpcTick& tick, double t, double relay_seconds, ClosedLoopResult& res) {
  res.slowest_ms.push_back(1e3 * tick.slowest_seconds);
  res.wall_ms.push_back(1e3 * (tick.wall_seconds + relay_seconds));
  res.exchange_ms.push_back(1e3 * (tick.exchange_seconds + relay_seconds));
  if (res.wall_ms.back() > res.deadline_ms) ++res.deadline_misses;
  res.residual.push_back(tick.residual);
  res.force_residual.push_back(tick.force_residual);
  if (tick.status != ConsensusStatus::SubsystemFailed) res.node_residual.addTick(tick.node_residual);
  ++res.ticks;
  if (tick.status == ConsensusStatus::SubsystemFailed) {
    ++res.failed_ticks;
    res.last_failed_tick_time = t;
    if (res.failures.find(tick.failure) == std::string::npos)
      res.failures += (res.failures.empty() ? "" : "; ") + tick.failure;
  }
}

/// The stand-up's measures: the largest nose-up pitch, the distance walked upright (pitch
/// >= 1 rad, no lifted foot down) and the touchdowns of the lifted feet.
struct StandUpTracker {
  const StandUpSettings& settings;
  double max_pitch = -M_PI, upright_distance = 0.0, last_x;
  int touchdowns = 0;

  void sample(double t, const VecX& q, const std::vector<bool>& touching) {
    const double pitch = noseUpPitch(Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix());
    max_pitch = std::max(max_pitch, pitch);
    bool lifted_down = false;
    for (int c : settings.lifted) lifted_down = lifted_down || (t >= liftOffTime(settings) && touching[c]);
    touchdowns += lifted_down;
    if (pitch >= 1.0 && !lifted_down) upright_distance += q[0] - last_x;
    last_x = q[0];
  }
};

/// The tracking errors after the first second: forward velocity, velocity error, end effector.
struct TrackingErrors {
  double vx_sum = 0.0, err_sq = 0.0, ee_err_sq = 0.0;
  int samples = 0;

  void sample(double t, const VecX& q, const VecX& v, const MotionCommand& command, const BuiltProblem& built,
              RobotData& kinematics) {
    vx_sum += v[0];
    err_sq += std::pow(v[0] - command.base_velocity.x(), 2) + std::pow(v[1] - command.base_velocity.y(), 2);
    ++samples;
    if (built.end_effector >= 0) {
      const RobotModel& model = *built.model;
      forwardKinematics(model, kinematics, q);
      const Vec3 target = built.end_effector_origin + built.end_effector_path.at(t);
      ee_err_sq += (framePlacement(model, kinematics, built.end_effector).p - target).squaredNorm();
    }
  }
};

/// The run's summary figures and its health verdict, once the loop has ended.
void finishResult(ClosedLoopResult& res, const TrackingErrors& e, const StandUpTracker& stand_up,
                  double duration, bool tracks_end_effector, const PushSchedule& pushes,
                  const JointHealthMonitor& health) {
  res.simulated_seconds = res.fell ? res.fell_at : duration;
  // The pushes the robot received: not those scheduled after its fall, nor one whose random
  // time in the last interval fell past the end of the run.
  res.pushes =
      static_cast<int>(std::count_if(pushes.pushes().begin(), pushes.pushes().end(),
                                     [&](const auto& p) { return p.begin < res.simulated_seconds; }));
  res.mean_forward_velocity = e.samples ? e.vx_sum / e.samples : NAN;
  res.velocity_rms_error = e.samples ? std::sqrt(e.err_sq / e.samples) : NAN;
  if (tracks_end_effector && e.samples) res.end_effector_rms_error = std::sqrt(e.ee_err_sq / e.samples);
  if (stand_up.settings.enabled) {
    res.max_pitch = stand_up.max_pitch;
    res.upright_distance = stand_up.upright_distance;
    res.lifted_touchdowns = stand_up.touchdowns;
  }
  res.joints = health.joints();
  RunFacts facts;
  facts.fell = res.fell;
  facts.fall_reason = res.fall_reason;
  facts.fell_at = res.fell_at;
  facts.ticks = res.ticks;
  facts.failed_ticks = res.failed_ticks;
  facts.deadline_misses = res.deadline_misses;
  res.failed_at_end =
      res.failed_ticks > 0 && res.last_failed_tick_time >= res.simulated_seconds - HealthLimits::kQuietTail;
  facts.failed_in_quiet_tail = res.failed_at_end;
  facts.consensus = res.hasBaseConsensus();
  facts.residual_median = quantile(res.residual, 0.5);
  for (std::size_t k = 0; k < res.tilt.size(); ++k)
    if (res.tilt_time[k] >= res.simulated_seconds - HealthLimits::kQuietTail)
      res.end_tilt = std::max(res.end_tilt, res.tilt[k]);
  facts.end_tilt = res.end_tilt;
  res.verdict = judgeHealth(res.joints, facts);
}

/// With --fault: the subsystem's backend wrapped to fail as asked at the ticks `tick`
/// counts; else nothing.
SolverDecorator faultInjector(const ClosedLoopOptions& o, double mpc_rate, const int* tick) {
  if (!o.fault) return {};
  // Late by one and a half MPC periods: past the tick's deadline whatever the solve costs.
  const double late = 1.5 / mpc_rate;
  const FaultSpec fault = *o.fault;
  return [fault, tick, late](const SubsystemSpec& spec, SolverHandle solver) {
    return spec.name == fault.subsystem ? injectFault(std::move(solver), fault, tick, late)
                                        : std::move(solver);
  };
}

/// The simulated seconds (the options', else the scenario's), at least one MPC period and
/// after every snapshot.
double runDuration(const ClosedLoopOptions& o, const ScenarioConfig& sc) {
  const double duration = o.duration > 0 ? o.duration : sc.duration;
  if (duration < 1.0 / sc.mpc_rate)
    throw std::runtime_error("duration " + std::to_string(duration) + " s is shorter than one MPC period (" +
                             std::to_string(1.0 / sc.mpc_rate) + " s at " + sc.file + ": scenario.mpc_rate)");
  for (double t : o.snapshot_times)
    if (t > duration)
      throw std::runtime_error("--snapshots: " + std::to_string(t) + " s is past the end of the run (" +
                               std::to_string(duration) + " s)");
  return duration;
}

/// A process that solves subsystems for the root: the first plan, then a tick on every
/// measurement the root sends, until the run ends.
void followRoot(ScenarioMpc& mpc, ConsensusTransport& transport, int& tick_index) {
  mpc.start();
  MeasurementRelay relay(&transport);
  double t = 0.0;
  VecX q = mpc.nominalConfiguration(), v = VecX::Zero(mpc.model().nv);
  while (relay.receive(t, q, v)) {
    ++tick_index;  // the fault injection counts ticks in the process that solves
    mpc.update(t, q, v);
  }
}

}  // namespace

// Set-up, then one physics step per loop iteration in the order the simulator needs
// (state, tick, torques, step, checks, records): its parts are the helpers above.
ClosedLoopResult runClosedLoop(const ScenarioConfig& sc, const ClosedLoopOptions& o) {
  ClosedLoopResult res;
  int tick_index = 0;  // MPC ticks since the start, for fault injection
  ScenarioMpcOptions mpc_options;
  if (!o.split.empty()) mpc_options.split = loadSplitConfig(o.split);
  mpc_options.plugin_path = o.plugin_path;
  mpc_options.decorate = faultInjector(o, sc.mpc_rate, &tick_index);
  ScenarioMpc mpc(sc, mpc_options);
  res.split = mpc.splitFile();
  const ProblemConfig& config = mpc.config();
  const BuiltProblem& built = mpc.built();
  const RobotModel& model = mpc.model();
  for (const auto& s : mpc.split().subsystems) {
    res.subsystems.push_back(s.name);
    if (s.owns_base) res.base_owners.push_back(s.name);
  }
  if (o.fault && !o.fault->onPlant() &&
      std::find(res.subsystems.begin(), res.subsystems.end(), o.fault->subsystem) == res.subsystems.end())
    throw std::invalid_argument("--fault: no subsystem '" + o.fault->subsystem + "' in " + res.split +
                                " (closest: " + closestNames(o.fault->subsystem, res.subsystems) + ")");

  std::shared_ptr<ConsensusTransport> transport;
  if (o.transport) {
    transport = o.transport(res.subsystems);
    res.transport = transport->describe();
    mpc.setTransport(transport);
    if (!transport->isRoot()) {
      followRoot(mpc, *transport, tick_index);
      res.follower = true;
      return res;
    }
  }
  MeasurementRelay relay(transport.get());

  const VecX& q_nom = mpc.nominalConfiguration();
  const MotionCommand& command = built.command;
  res.node_residual.time.assign(1, 0.0);
  for (double dt : config.dt) res.node_residual.time.push_back(res.node_residual.time.back() + dt);
  Simulator sim(model, sc.mjcf, config.feet);
  sim.setState(q_nom, VecX::Zero(model.nv));
  checkGroundHeight(sim, config, sc.mjcf);
  // Joint-level gains from the simulated robot's inertia at the standing pose, checked
  // against the physics step before anything runs.
  const JointGains gains = mpc.gains(sim.massMatrix(), sim.timestep());
  res.kp = gains.kp;
  res.kd = gains.kd;
  res.reflected_inertia = gains.inertia;
  VecX tau_lower, tau_upper;
  sim.torqueRange(tau_lower, tau_upper);
  JointHealthMonitor health(model, tau_lower, tau_upper, sim.timestep());
  // The robot stands still before the clock runs: the first plan is a full solve of the
  // whole-body problem (the problem's own backend), then the split's ADMM iterations from it.
  mpc.start();

  const double duration = runDuration(o, sc);
  res.robot_mass = model.totalMass();
  res.push_max_force = pushForceBound(sc.pushes, res.robot_mass);
  res.push_duration = sc.pushes.duration;
  const PushSchedule pushes = o.only_push ? PushSchedule(*o.only_push)
                                          : PushSchedule(sc.pushes, res.push_max_force, duration, o.seed);
  res.commanded_velocity = command.base_velocity.x();
  const double h = sim.timestep(), period = 1.0 / sc.mpc_rate;
  res.deadline_ms = 1e3 * period;
  const int steps = static_cast<int>(std::round(duration / h));
  const int steps_per_tick = std::max(1, static_cast<int>(std::round(period / h)));
  const double nominal_height = q_nom[2];

  ClosedLoopLog log(o.log_csv, model, config.feet, mpc.engine().subsystems());
  ScenePictures pictures(sim, o.snapshot_times, o.picture_dir, o.video_path, o.image_width, o.image_height,
                         o.video_fps);
  StandUpTracker stand_up{config.gait.stand_up, -M_PI, 0.0, q_nom[0]};
  VecX q, v, tau(model.nj), tau_applied;
  std::vector<bool> contacts_now;
  TrackingErrors errors;
  RobotData kinematics(model);
  MpcTick tick;
  // A run ended by a state or torque that is not finite, not by a fall (counted as one).
  auto stopRun = [&res](double t, std::string reason) {
    res.fell = res.stopped = true;
    res.fell_at = t;
    res.fall_reason = std::move(reason);
  };
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    sim.state(q, v);
    if (!q.allFinite() || !v.allFinite()) {
      stopRun(t, "the simulated state is not finite");
      break;
    }
    const bool is_tick = i % steps_per_tick == 0;
    const bool solved = is_tick && i > 0;  // the first plan was made before the clock ran
    if (solved) {
      ++tick_index;
      double relay_seconds = 0.0;  // nothing to hand on in one process
      if (transport) {
        const auto relay_start = std::chrono::steady_clock::now();
        relay.send(t, q, v);
        relay_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - relay_start).count();
      }
      try {
        tick = mpc.update(t, q, v);
      } catch (const std::runtime_error& e) {  // a transport that lost a process
        throw std::runtime_error("MPC tick " + std::to_string(tick_index) + " at t = " + std::to_string(t) +
                                 " s: " + e.what());
      }
      recordTick(tick, t, relay_seconds, res);
      if (model.base == BaseType::Floating) recordTilt(q, mpc.controller().references().front(), t, res);
      if (o.fault && o.fault->onPlant() && o.fault->activeAt(tick_index)) {
        VecX diverged = v;  // the simulation's, not the measurement the torques come from
        diverged[0] = std::numeric_limits<double>::quiet_NaN();
        sim.setState(q, diverged);
      }
    }
    const MpcCommand& cmd = mpc.commandAt(t);
    jointTorques(gains, cmd.tau_ff, cmd.q_des, cmd.v_des, q, v, tau);
    if (!tau.allFinite()) {
      stopRun(t, "the commanded joint torques are not finite");
      break;
    }
    const Vec3 push = pushes.at(t);
    sim.setJointTorques(tau);
    sim.setTrunkForce(push);
    pictures.at(sim, i, t, res.snapshots);
    if (log.open()) contacts_now = sim.footContacts();
    sim.step();
    if (std::string diverged = sim.divergence(); !diverged.empty()) {
      stopRun(t, std::move(diverged));
      break;
    }
    tau_applied = sim.appliedJointTorques();
    health.sample(t, tau, tau_applied, v.tail(model.nj), solved);
    if (log.open()) log.row(t, q, v, tau, tau_applied, contacts_now, push, is_tick, solved, tick, res);
    if (stand_up.settings.enabled) {
      const std::vector<bool> feet_touching = sim.footContacts();
      std::vector<bool> touching;  // per contact point, from its foot
      for (int f : config.contact_foot) touching.push_back(feet_touching[static_cast<std::size_t>(f)]);
      stand_up.sample(t, q, touching);
    }
    if (std::string reason = fallReason(q, nominal_height, stand_up.settings.enabled); !reason.empty()) {
      res.fell = true;
      res.fell_at = t;
      res.fall_reason = std::move(reason);
      break;
    }
    if (t >= 1.0) errors.sample(t, q, v, command, built, kinematics);
  }
  relay.end();
  pictures.close();
  finishResult(res, errors, stand_up, duration, built.end_effector >= 0, pushes, health);
  return res;
}

void NodeResidualProfile::addTick(const std::vector<double>& node_residual) {
  if (node_residual.empty()) return;
  squared.resize(node_residual.size(), 0.0);
  for (std::size_t k = 0; k < node_residual.size(); ++k) squared[k] += node_residual[k] * node_residual[k];
  ++ticks;
}

void NodeResidualProfile::add(const NodeResidualProfile& other) {
  squared.resize(std::max(squared.size(), other.squared.size()), 0.0);
  for (std::size_t k = 0; k < other.squared.size(); ++k) squared[k] += other.squared[k];
  ticks += other.ticks;
  if (time.empty()) time = other.time;
}

std::vector<double> NodeResidualProfile::rms() const {
  std::vector<double> r;
  if (ticks <= 0) return r;
  for (double s : squared) r.push_back(std::sqrt(s / ticks));
  return r;
}

double NodeResidualProfile::tailShare(double fraction) const {
  double total = 0.0, tail = 0.0;
  const std::size_t n = squared.size();
  const std::size_t first = n - static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(n)));
  for (std::size_t k = 0; k < n; ++k) {
    total += squared[k];
    if (k >= first) tail += squared[k];
  }
  return total > 0.0 ? tail / total : NAN;
}

void writeNodeResidualCsv(const std::string& path, const std::vector<std::string>& labels,
                          const std::vector<const NodeResidualProfile*>& profiles) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write");
  f << "mpc,node,time_ahead,rms_residual\n";
  for (std::size_t l = 0; l < labels.size(); ++l) {
    const NodeResidualProfile& p = *profiles[l];
    const std::vector<double> rms = p.rms();
    for (std::size_t k = 0; k < rms.size(); ++k)
      f << labels[l] << ',' << k << ',' << (k < p.time.size() ? p.time[k] : NAN) << ',' << rms[k] << '\n';
  }
}

}  // namespace dwmpc::app
