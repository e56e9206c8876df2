#pragma once
// One closed-loop run: MuJoCo physics at the MJCF's rate, the MPC at the scenario's rate
// on the consensus engine, joint PD around the prediction, seeded pushes. Simulated time
// does not depend on compute time; every solve time is recorded.
#include <cmath>
#include <dwmpc/subsystems/consensus_transport.hpp>
#include <dwmpc/subsystems/push_schedule.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fault_injection.hpp"
#include "run_health.hpp"

namespace dwmpc::app {

struct ClosedLoopOptions {
  std::string split;     // empty: the scenario's
  double duration = -1;  // < 0: the scenario's
  unsigned seed = 1;
  std::string log_csv;  // empty: no log
  std::vector<std::string> plugin_path;
  // Pictures, rendered headless (dwmpc/mujoco/renderer.hpp):
  std::vector<double> snapshot_times;  // [s] a PNG each, in picture_dir
  std::string video_path;              // empty: no MP4
  std::string picture_dir = ".";
  int image_width = 960, image_height = 540;
  double video_fps = 30.0;
  std::optional<FaultSpec> fault;          // a subsystem's backend misbehaving during some ticks
  std::optional<ScheduledPush> only_push;  // instead of the scenario's pushes
  // Subsystems in other processes (--transport mpi): the root runs the loop, the others
  // solve their subsystems on the measurements it sends. Empty: all in this process.
  TransportFactory transport;
};

/// Where along the horizon the subsystems disagree, over ticks (and runs): per node
/// k = 0..N the sum of ||r_k||_2^2 over the ticks whose iteration did not fail.
struct NodeResidualProfile {
  std::vector<double> squared;
  int ticks = 0;
  std::vector<double> time;  // [s] node k's time ahead of the tick
  void addTick(const std::vector<double>& node_residual);
  void add(const NodeResidualProfile& other);  // another run's ticks
  std::vector<double> rms() const;             // per node, over the ticks; empty without ticks
  double tailShare(double fraction) const;     // of the squared residual, on the last nodes
};

struct ClosedLoopResult {
  bool fell = false;
  double fell_at = -1.0;
  std::string fall_reason;  // trunk low, tipped over, or the state not finite
  bool stopped = false;     // fell: the run ended on a non-finite state or torque, not a fall
  double mean_forward_velocity = 0.0, commanded_velocity = 0.0;
  double velocity_rms_error = 0.0;  // base (vx, vy) against the command, after the first second
  std::vector<double> slowest_ms, wall_ms, residual;  // per MPC tick
  std::vector<double> force_residual;                 // per MPC tick: the shared contact forces' [N]
  std::vector<double> exchange_ms;  // per MPC tick, of wall_ms: between processes (measurement included)
  std::string transport;            // where the subsystems ran, e.g. "mpi, 3 processes: front on rank 0, ..."
  bool follower = false;            // this process solved subsystems for the root: no figures here
  NodeResidualProfile node_residual;  // where along the horizon the subsystems disagree
  int ticks = 0, failed_ticks = 0, pushes = 0;
  std::string failures;  // what failed at the failed ticks: each distinct report once, in order
  // A tick's plan is due by the next tick: the MPC period is its deadline. The simulation
  // waits for every plan, so a tick over it would have arrived late in real time on this
  // machine; counted on the tick's wall time (exchange and dual update included).
  double deadline_ms = NAN;
  int deadline_misses = 0;
  double simulated_seconds = 0.0;
  std::string split;
  std::vector<std::string> subsystems;
  std::vector<std::string> base_owners;  // the subsystems with the floating base
  /// Several subsystems hold the base: a base-twist consensus, and a residual to judge. With
  /// one, the others take its motion as a parameter (the residual is zero by construction).
  bool hasBaseConsensus() const { return base_owners.size() > 1; }
  std::vector<std::string> snapshots;   // files written
  double end_effector_rms_error = NAN;  // [m] against its path after the first second (NaN: none)
  // Stand-up scenarios (problem [stand_up]); NaN otherwise:
  double max_pitch = NAN;         // [rad] largest nose-up base pitch
  double upright_distance = NAN;  // [m] forward base travel while upright (pitch >= 1 rad) with
                                  // the lifted feet off the ground
  int lifted_touchdowns = 0;      // physics steps in which a lifted foot touched the floor
  // [rad] The angle, at each tick, between the base's measured up axis and the one its
  // reference plans for the tick's first node: the largest, when (s; -1: no tick), and the
  // largest over the run's last HealthLimits::kQuietTail seconds (where a plan that lost the
  // robot's attitude shows; a stand-up is far from its reference while it rises).
  std::vector<double> tilt, tilt_time;
  double max_tilt = 0.0, max_tilt_at = -1.0, end_tilt = 0.0;
  // Health (run_health.hpp): per joint, then the verdict over everything above.
  std::vector<JointHealth> joints;
  VecX kp, kd;                        // the joint-level gains the run used
  VecX reflected_inertia;             // [kg m^2] per joint, that the derived gains stand on
  double last_failed_tick_time = -1;  // [s]
  bool failed_at_end = false;         // a failed tick in the run's last HealthLimits::kQuietTail seconds
  HealthVerdict verdict;
  double push_max_force = 0.0;  // [N] the pushes' bound on this robot
  double push_duration = 0.0;   // [s]
  double robot_mass = 0.0;      // [kg]
};

ClosedLoopResult runClosedLoop(const ScenarioConfig& scenario, const ClosedLoopOptions& options);

/// Writes node, time ahead and rms residual per node (CSV) for each labelled profile.
void writeNodeResidualCsv(const std::string& path, const std::vector<std::string>& labels,
                          const std::vector<const NodeResidualProfile*>& profiles);

}  // namespace dwmpc::app
