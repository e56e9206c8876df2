#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/solver/configured_solver.hpp>
#include <dwmpc/subsystems/scenario_mpc.hpp>
#include <stdexcept>

namespace dwmpc {

ScenarioMpc::ScenarioMpc(ScenarioConfig scenario, const ScenarioMpcOptions& options)
    : scenario_(std::move(scenario)),
      split_file_(options.split_config    ? options.split_config->file
                  : options.split.empty() ? scenario_.split
                                          : options.split),
      problem_(loadProblemConfig(scenario_.problem)),
      registry_(makeRegistry(options.plugin_path, problem_)),
      setup_(makeDistributedSetup(
          problem_, options.split_config ? *options.split_config : loadSplitConfig(split_file_), registry_,
          [this](ConsensusSettings& c) { scenario_.consensus.applyTo(c); }, options.decorate)),
      q_nominal_(setup_.built.ocp->initialConfiguration()) {
  const RobotModel& m = model();
  const BuiltProblem& b = setup_.built;
  mpc_ = std::make_unique<MpcController>(m, *setup_.dist.engine, setup_.config.gait, b.command,
                                         q_nominal_.tail(m.nj), referenceStartAt(m, b.contacts, q_nominal_),
                                         setup_.config.dt, scenario_.iterations_per_tick);
  if (b.end_effector >= 0) mpc_->setEndEffectorPath(b.end_effector_path, b.end_effector_origin);
  mpc_->setJointReference(scenario_.low_level.reference);
}

JointGains ScenarioMpc::gains(const MatX& mass_matrix, double h) const {
  JointGains g = jointGains(model(), mass_matrix, scenario_.low_level);
  if (const std::string unstable = unstableGains(model(), mass_matrix, g, h); !unstable.empty())
    throw ConfigError(scenario_.file + ": low_level: " + unstable);
  return g;
}

ConsensusReport ScenarioMpc::start() {
  OcpTrajectory plan = setup_.built.initial_guess;
  SolverHandle central = makeSolver(registry_, setup_.config.backend, setup_.config);
  central->setup(*setup_.built.ocp);
  if (const SolverStatus s = central->solve(plan); isFailure(s))
    throw std::runtime_error(scenario_.problem + ": the first plan did not solve (" +
                             std::string(toString(s)) + ")");
  return mpc_->start(q_nominal_, VecX::Zero(model().nv), plan, scenario_.startup_iterations);
}

}  // namespace dwmpc
