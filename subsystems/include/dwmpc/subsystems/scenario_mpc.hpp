#pragma once
// A scenario's MPC as the closed loop runs it: the problem, the split's consensus engine
// and backends, the MPC controller at the nominal standing pose, the joint-level gains
// and the first plan before the clock runs. `dwmpc sim` and Python's dwmpc.Mpc build it
// here, so a loop written in Python ticks the same MPC as the command line.
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <dwmpc/subsystems/joint_gains.hpp>
#include <dwmpc/subsystems/mpc_controller.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dwmpc {

struct ScenarioMpcOptions {
  std::optional<SplitConfig> split;  // read (from a file or in memory); none: the scenario's
  std::vector<std::string> plugin_path;
  SolverDecorator decorate;  // when given, wraps each subsystem's backend (fault injection)
};

class ScenarioMpc {
 public:
  /// Loads the scenario's problem and split and makes their backends; throws ConfigError
  /// naming the file and key, PluginError for a backend that cannot be loaded.
  ScenarioMpc(ScenarioConfig scenario, const ScenarioMpcOptions& options = {});
  ScenarioMpc(const ScenarioMpc&) = delete;
  ScenarioMpc& operator=(const ScenarioMpc&) = delete;

  const ScenarioConfig& scenario() const { return scenario_; }
  /// The split's file (the name it was given when read in memory).
  const std::string& splitFile() const { return split().file; }
  const ProblemConfig& config() const { return distributed_.setup.config; }
  const BuiltProblem& built() const { return distributed_.setup.built; }
  const SplitConfig& split() const { return distributed_.setup.split; }
  const RobotModel& model() const { return *built().model; }
  const ConsensusEngine& engine() const { return *distributed_.setup.dist.engine; }
  MpcController& controller() { return *mpc_; }
  /// The standing configuration a run starts from (at rest).
  const VecX& nominalConfiguration() const { return q_nominal_; }
  /// [s] between ticks, 1 / scenario.mpc_rate; a tick's plan is due by the next tick.
  double period() const { return 1.0 / scenario_.mpc_rate; }

  /// The joint-level gains from the simulated robot's joint-space inertia at the standing
  /// pose and its physics step h; throws ConfigError naming the scenario and the joint
  /// when they are unstable at h.
  JointGains gains(const MatX& mass_matrix, double h) const;
  /// Solve only this process's subsystems and exchange the rest (consensus_transport.hpp);
  /// before start().
  void setTransport(std::shared_ptr<ConsensusTransport> transport);
  /// The plan before the clock runs: a full solve of the whole-body problem by its own
  /// backend, then the scenario's start-up ADMM iterations from it, at rest at the nominal
  /// pose. Throws std::runtime_error when the full solve fails.
  ConsensusReport start();
  /// One MPC tick with the measured state; valid until the next tick.
  const MpcTick& update(double t, const VecX& q, const VecX& v) { return mpc_->update(t, q, v); }
  /// The joint-level command at time t since the last tick.
  const MpcCommand& commandAt(double t) { return mpc_->commandAt(t); }

 private:
  ScenarioConfig scenario_;
  RegisteredDistributedSetup distributed_;
  VecX q_nominal_;
  std::unique_ptr<MpcController> mpc_;
};

}  // namespace dwmpc
