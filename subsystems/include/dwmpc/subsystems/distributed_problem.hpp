#pragma once
// A whole-body problem plus a split definition, made runnable: one local OcpProblem per
// subsystem (floating base, own joints and contacts; the others' joints and accelerations
// are parameters, their contact forces too unless shared), the backend each subsystem asked for, and the
// consensus engine over them.

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/subsystems/consensus_engine.hpp>
#include <dwmpc/subsystems/split_config.hpp>
#include <functional>
#include <memory>

namespace dwmpc {

/// The local problem of one subsystem: the whole-body problem's horizon, weights, limits,
/// references and initial state on the subsystem's own coordinates. With
/// share_contact_forces a subsystem with the base also optimises copies of every other
/// contact's force (OcpProblem shared contacts).
std::unique_ptr<OcpProblem> makeLocalProblem(const OcpProblem& whole, const SubsystemSpec& spec,
                                             bool share_contact_forces = false);

struct DistributedProblem {
  std::vector<std::unique_ptr<OcpProblem>> problems;
  std::vector<SolverHandle> solvers;
  std::unique_ptr<ConsensusEngine> engine;
};

/// split must be resolved (resolveSplit). Backends come from the registry (an unknown name
/// is a PluginError listing what was found where); bad backend options are ConfigErrors
/// naming the split file and the subsystem's options table.
/// decorate, when given, wraps each subsystem's solver once it is set up (fault injection).
using SolverDecorator = std::function<SolverHandle(const SubsystemSpec&, SolverHandle)>;
DistributedProblem makeDistributed(const OcpProblem& whole, const SplitConfig& split,
                                   const SolverRegistry& registry, const SolverDecorator& decorate = {});

/// What every command and benchmark that runs a split builds, in one place: the problem
/// from its configuration, the split resolved on its robot, the caller's changes to the
/// consensus settings, then the local problems, their backends and the engine.
struct DistributedSetup {
  ProblemConfig config;
  BuiltProblem built;
  SplitConfig split;
  DistributedProblem dist;
};

/// adjust, when given, changes the split's consensus settings before the engine is made (a
/// scenario's [consensus] table, a command-line flag); decorate as for makeDistributed.
using ConsensusAdjustment = std::function<void(ConsensusSettings&)>;
DistributedSetup makeDistributedSetup(ProblemConfig config, const std::string& split_file,
                                      const SolverRegistry& registry, const ConsensusAdjustment& adjust = {},
                                      const SolverDecorator& decorate = {});
/// The same with the split already read.
DistributedSetup makeDistributedSetup(ProblemConfig config, SplitConfig split, const SolverRegistry& registry,
                                      const ConsensusAdjustment& adjust = {},
                                      const SolverDecorator& decorate = {});

/// A distributed setup with the registry its backends came from (makeRegistry over the
/// plugin path and the problem's), what `solve --split`, `study convergence`, the scenario
/// MPC and Python's DistributedSolver hold. The registry is declared first: the setup's
/// solvers go before the plugins they came from.
struct RegisteredDistributedSetup {
  RegisteredDistributedSetup(ProblemConfig config, SplitConfig split,
                             const std::vector<std::string>& plugin_path,
                             const ConsensusAdjustment& adjust = {}, const SolverDecorator& decorate = {});
  const SolverRegistry registry;
  DistributedSetup setup;
};

/// The adjustment of an --exchange-sensitivities flag: exchanged when asked, else as the
/// split has it.
ConsensusAdjustment exchangeSensitivitiesWhenAsked(bool asked);

}  // namespace dwmpc
