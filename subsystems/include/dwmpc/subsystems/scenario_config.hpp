#pragma once
// A closed-loop scenario (configs/scenarios/*.toml): which problem (robot, horizon, gait,
// command, weights) and split the MPC uses, the MuJoCo model, rates, the low-level joint
// control and the random pushes. Paths are relative to the file.

#include <dwmpc/config/joint_overrides.hpp>
#include <dwmpc/subsystems/consensus_settings.hpp>
#include <dwmpc/subsystems/joint_reference.hpp>
#include <string>
#include <vector>

namespace dwmpc {

/// Simulated seconds a run may last, in the file and on the command line: a few hours of
/// simulation is far beyond any study, and bounds the push schedule and the log.
constexpr double kMinScenarioDuration = 1e-3, kMaxScenarioDuration = 1e4;
/// The shortest interval between pushes [s]: bounds the schedule to a million pushes.
constexpr double kMinPushInterval = 1e-2;

/// The joint-level loop (dwmpc/control/joint_gains.hpp): gains derived per joint for a
/// bandwidth and damping ratio, overridden per joint or prefix.
struct LowLevelSettings {
  // Over-damped at 15 Hz: the trot's consensus residual and velocity of the former uniform
  // kp 60 / kd 3, and the arm's wrist stable (docs/benchmarks.md).
  double bandwidth_hz = 15.0;
  double damping_ratio = 1.5;
  std::vector<JointOverride> kp, kd;  // the longest matching prefix wins
  JointReference reference = JointReference::Interpolated;
};

/// Pushes are sized by the velocity change they give the robot's centre of mass (an
/// impulse per kg), so that one scenario pushes a 2.5 kg and a 50 kg robot alike.
struct PushSettings {
  double max_velocity_change = 0.12;  // [m/s]: 30 N x 0.1 s on the shipped 24.9 kg quadruped
  double max_force = 0.0;             // [N] > 0: a force whatever the robot, instead
  double duration = 0.1;              // [s]
  double interval = 1.0;              // [s] one push per interval
  double start = 0.5;                 // [s]
};

struct ScenarioConfig {
  std::string file;
  std::string problem, split, mjcf;  // resolved paths
  double duration = 5.0;
  double mpc_rate = 50.0;
  int startup_iterations = 30;
  int iterations_per_tick = 1;  // ADMM iterations per MPC tick (the paper: one)
  LowLevelSettings low_level;
  PushSettings pushes;
  // Over the split's [consensus]: receding-horizon MPC wants other weights than solving to
  // convergence (docs/benchmarks.md).
  ConsensusOverrides consensus;
};

/// Throws ConfigError naming the file and key for anything missing, mistyped or out of range.
ScenarioConfig loadScenarioConfig(const std::string& path);

}  // namespace dwmpc
