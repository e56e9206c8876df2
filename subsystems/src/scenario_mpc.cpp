#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/solver/configured_solver.hpp>
#include <dwmpc/subsystems/scenario_mpc.hpp>
#include <stdexcept>

namespace dwmpc {

ScenarioMpc::ScenarioMpc(ScenarioConfig scenario, const ScenarioMpcOptions& options)
    : scenario_(std::move(scenario)),
      // Braces: the problem file is read before the scenario's split file.
      distributed_{loadProblemConfig(scenario_.problem),
                   options.split ? *options.split : loadSplitConfig(scenario_.split), options.plugin_path,
                   [this](ConsensusSettings& c) { scenario_.consensus.applyTo(c); }, options.decorate},
      q_nominal_(built().ocp->initialConfiguration()) {
  const RobotModel& m = model();
  const BuiltProblem& b = built();
  mpc_ = std::make_unique<MpcController>(m, *distributed_.setup.dist.engine, config().gait, b.command,
                                         q_nominal_.tail(m.nj), referenceStartAt(m, b.contacts, q_nominal_),
                                         config().dt, scenario_.iterations_per_tick);
  if (b.end_effector >= 0) mpc_->setEndEffectorPath(b.end_effector_path, b.end_effector_origin);
  mpc_->setJointReference(scenario_.low_level.reference);
}

JointGains ScenarioMpc::gains(const MatX& mass_matrix, double h) const {
  JointGains g = jointGains(model(), mass_matrix, scenario_.low_level);
  if (const std::string unstable = unstableGains(model(), mass_matrix, g, h); !unstable.empty())
    throw ConfigError(scenario_.file + ": low_level: " + unstable);
  return g;
}

void ScenarioMpc::setTransport(std::shared_ptr<ConsensusTransport> transport) {
  distributed_.setup.dist.engine->setTransport(std::move(transport));
}

ConsensusReport ScenarioMpc::start() {
  OcpTrajectory plan = built().initial_guess;
  // Over a transport the root's plan starts every process (ConsensusEngine::setTrajectory).
  if (!engine().transport() || engine().transport()->isRoot()) {
    SolverHandle central = makeSolver(distributed_.registry, config().backend, config());
    central->setup(*built().ocp);
    if (const SolverStatus s = central->solve(plan); isFailure(s))
      throw std::runtime_error(scenario_.problem + ": the first plan did not solve (" +
                               std::string(toString(s)) + ")");
  }
  return mpc_->start(q_nominal_, VecX::Zero(model().nv), plan, scenario_.startup_iterations);
}

}  // namespace dwmpc
