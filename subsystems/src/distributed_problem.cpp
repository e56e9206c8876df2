#include <algorithm>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/solver/configured_solver.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>

namespace dwmpc {

std::unique_ptr<OcpProblem> makeLocalProblem(const OcpProblem& whole, const SubsystemSpec& spec,
                                             bool share_contact_forces) {
  std::vector<int> shared;
  if (share_contact_forces && spec.owns_base)
    for (int c = 0; c < static_cast<int>(whole.contactFrames().size()); ++c)
      if (std::find(spec.contact_indices.begin(), spec.contact_indices.end(), c) ==
          spec.contact_indices.end())
        shared.push_back(c);
  auto p = std::make_unique<OcpProblem>(whole.model(), whole.contactFrames(), spec.joint_indices,
                                        spec.contact_indices, whole.dt(), whole.weights(), whole.limits(),
                                        spec.owns_base, shared);
  p->setEndEffector(whole.endEffector());
  if (!whole.references().empty()) p->setReferences(whole.references());
  p->setInitialState(whole.initialConfiguration(), whole.initialVelocity());
  return p;
}

DistributedProblem makeDistributed(const OcpProblem& whole, const SplitConfig& split,
                                   const SolverRegistry& registry, const SolverDecorator& decorate) {
  DistributedProblem d;
  std::vector<ConsensusSubsystem> subsystems;
  for (const SubsystemSpec& spec : split.subsystems) {
    d.problems.push_back(makeLocalProblem(whole, spec, split.consensus.share_contact_forces));
    SolverHandle solver;
    try {
      solver = registry.create(spec.backend);
    } catch (const PluginError& e) {
      throw PluginError(split.file + ": subsystems." + spec.name + ".backend: " + e.what());
    }
    try {
      solver->setOptions(spec.options);
    } catch (const SolverError& e) {
      throw ConfigError(split.file + ": subsystems." + spec.name + ".options: " + e.what());
    }
    try {
      solver->setup(*d.problems.back());
    } catch (const SolverError& e) {
      throw ConfigError(split.file + ": subsystems." + spec.name + ": backend '" + spec.backend +
                        "' cannot serve this subsystem: " + e.what());
    }
    if (decorate) solver = decorate(spec, std::move(solver));
    subsystems.push_back({
        spec.name,
        d.problems.back().get(),
        solver.get(),
    });
    d.solvers.push_back(std::move(solver));
  }
  try {
    d.engine = std::make_unique<ConsensusEngine>(std::move(subsystems), split.consensus);
  } catch (const std::invalid_argument& e) {  // what the split asks that the engine cannot do
    throw ConfigError(split.file + ": " + e.what());
  }
  return d;
}

DistributedSetup makeDistributedSetup(ProblemConfig config, const std::string& split_file,
                                      const SolverRegistry& registry, const ConsensusAdjustment& adjust,
                                      const SolverDecorator& decorate) {
  return makeDistributedSetup(std::move(config), loadSplitConfig(split_file), registry, adjust, decorate);
}

DistributedSetup makeDistributedSetup(ProblemConfig config, SplitConfig split, const SolverRegistry& registry,
                                      const ConsensusAdjustment& adjust, const SolverDecorator& decorate) {
  DistributedSetup s;
  s.config = std::move(config);
  s.built = buildProblem(s.config);
  s.split = std::move(split);
  resolveSplit(s.split, *s.built.model, s.config.contacts);
  if (adjust) adjust(s.split.consensus);
  s.dist = makeDistributed(*s.built.ocp, s.split, registry, decorate);
  return s;
}

RegisteredDistributedSetup::RegisteredDistributedSetup(ProblemConfig config, SplitConfig split,
                                                       const std::vector<std::string>& plugin_path,
                                                       const ConsensusAdjustment& adjust,
                                                       const SolverDecorator& decorate)
    : registry(makeRegistry(plugin_path, config)),
      setup(makeDistributedSetup(std::move(config), std::move(split), registry, adjust, decorate)) {}

ConsensusAdjustment exchangeSensitivitiesWhenAsked(bool asked) {
  return [asked](ConsensusSettings& c) {
    if (asked) c.exchange_sensitivities = true;
  };
}

}  // namespace dwmpc
