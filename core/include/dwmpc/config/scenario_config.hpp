#pragma once
// A closed-loop scenario (configs/scenarios/*.toml): which problem (robot, horizon, gait,
// command, weights) and split the MPC uses, the MuJoCo model, rates, the low-level joint
// control and the random pushes. Paths are relative to the file.

#include <dwmpc/consensus/consensus_settings.hpp>
#include <string>

namespace dwmpc {

/// Simulated seconds a run may last, in the file and on the command line: a few hours of
/// simulation is far beyond any study, and bounds the push schedule and the log.
constexpr double kMinScenarioDuration = 1e-3, kMaxScenarioDuration = 1e4;
/// The shortest interval between pushes [s]: bounds the schedule to a million pushes.
constexpr double kMinPushInterval = 1e-2;

struct PushSettings {
  double max_force = 30.0;  // [N]
  double duration = 0.1;    // [s]
  double interval = 1.0;    // [s] one push per interval
  double start = 0.5;       // [s]
};

struct ScenarioConfig {
  std::string file;
  std::string problem, split, mjcf;  // resolved paths
  double duration = 5.0;
  double mpc_rate = 50.0;
  int startup_iterations = 30;
  int iterations_per_tick = 1;  // ADMM iterations per MPC tick (the paper: one)
  double kp = 20.0, kd = 1.0;
  PushSettings pushes;
};

/// Throws ConfigError naming the file and key for anything missing, mistyped or out of range.
ScenarioConfig loadScenarioConfig(const std::string& path);

/// The scenario's [consensus] table over the split's settings: receding-horizon MPC wants
/// other weights than solving to convergence (docs/benchmarks.md).
void applyScenarioConsensus(const ScenarioConfig& scenario, ConsensusSettings& settings);

}  // namespace dwmpc
