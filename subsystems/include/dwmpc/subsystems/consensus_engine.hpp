#pragma once
// Consensus ADMM over subsystems (design-notes section 1). Each subsystem is an
// OcpProblem that owns the floating base plus some joints and contacts, served by any
// SubsystemSolver. One iteration:
//   1. in parallel, every subsystem takes the others' joints, accelerations and contact
//      forces from the consensus trajectory of iterate n as parameters, gets its
//      consensus and proximal terms, and takes one Newton step (or solves, by setting);
//   2. the consensus base twist is the average over subsystems; each subsystem's
//      residual r_i = v_base,i - vbar along the horizon updates its scaled dual y_i += r_i.
// Stop when ||r||_2 < tolerance (and the local problems are feasible), or at the
// iteration limit. The centralised problem is the one-subsystem case of the same code.
//
// With shared contact forces (OcpProblem::sharedContacts()) every copy of a contact's
// force is kept in consensus the same way: the consensus force is the average of the
// copies, each copy has its scaled dual.
//
// A subsystem that does not own the base (OcpProblem::ownsBase(), e.g. an arm) takes the
// consensus base motion as a parameter and has no residual of its own.
//
// A subsystem whose solver fails (failure status, exception, NaN) is reported by name;
// the engine then keeps the last good iterate of every subsystem (with inner iterations,
// that of the last complete update: local iterates, consensus and duals agree).

#include <algorithm>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <dwmpc/solver/subsystem_solver.hpp>
#include <dwmpc/subsystems/consensus_settings.hpp>
#include <dwmpc/subsystems/consensus_terms.hpp>
#include <dwmpc/subsystems/consensus_transport.hpp>
#include <dwmpc/subsystems/worker_pool.hpp>
#include <functional>
#include <memory>
#include <string>

namespace dwmpc {

struct ConsensusSubsystem {
  std::string name;
  OcpProblem* problem = nullptr;      // not owned
  SubsystemSolver* solver = nullptr;  // not owned, set up on problem
};

enum class ConsensusStatus { Converged, IterationTaken, MaxIterations, SubsystemFailed };
const char* toString(ConsensusStatus status);

/// One ADMM iteration's record.
struct ConsensusIteration {
  double residual = 0.0;  // ||r||_2 over subsystems and nodes (base twist)
  /// ||r_k||_2 per node k = 0..N over the subsystems (node 0 is the measurement: zero): where
  /// along the horizon the subsystems disagree. Its squares sum to residual's square.
  std::vector<double> node_residual;
  double force_residual = 0.0;  // the same for the shared contact forces [N]
  double wall_seconds = 0.0;    // the whole iteration: parallel solves, exchange, duals
  /// Of wall_seconds, the time spent handing results between processes (a transport's
  /// exchanges, waiting for the slowest process included); 0 in one process.
  double exchange_seconds = 0.0;
  /// Each local solve's compute time: the CPU time of the thread that ran it, which is what
  /// the subsystem costs on a core of its own. With more subsystems than cores (three on
  /// this 2-core machine) the wall clock of a solve also counts the time it waited for a
  /// core; that shows in subsystem_wall_seconds and in wall_seconds. CPUs that share a
  /// physical core (virtual CPUs can) slow each other: then side-by-side solves also take
  /// more CPU time than alone (up to 1.5x measured on this machine, docs/benchmarks.md).
  double slowest_seconds = 0.0;
  std::vector<double> subsystem_seconds;
  std::vector<double> subsystem_wall_seconds;
  std::vector<double> subsystem_violation;  // at the local step's linearisation point
  std::vector<SolverStatus> subsystem_status;
  /// The largest local constraint violation.
  double worstViolation() const {
    double worst = 0.0;
    for (double v : subsystem_violation) worst = std::max(worst, v);
    return worst;
  }
};

struct ConsensusReport {
  ConsensusStatus status = ConsensusStatus::MaxIterations;
  int iterations = 0;
  std::vector<ConsensusIteration> history;
  std::string failed_subsystem;  // names, comma separated, when status is SubsystemFailed
  std::string failure;           // what went wrong there
};

class ConsensusEngine {
 public:
  ConsensusEngine(std::vector<ConsensusSubsystem> subsystems, ConsensusSettings settings = {});
  ~ConsensusEngine();

  const std::vector<ConsensusSubsystem>& subsystems() const { return subsystems_; }
  const ConsensusSettings& settings() const { return settings_; }

  /// Solves only this process's subsystems and exchanges the iterates through transport
  /// (consensus_transport.hpp); before setTrajectory. Null: every subsystem here.
  void setTransport(std::shared_ptr<ConsensusTransport> transport);
  const ConsensusTransport* transport() const { return transport_.get(); }

  /// Initial guess of every subsystem and of the consensus; duals to zero unless kept.
  /// With a transport every process starts from the root's.
  void setTrajectory(const OcpTrajectory& w, bool keep_duals = false);
  /// The consensus trajectory: base averaged, everything else from its owner.
  const OcpTrajectory& trajectory() const { return consensus_; }
  /// One subsystem's own iterate (its base is its own, not the average).
  const OcpTrajectory& localTrajectory(int i) const { return local_[i]; }

  /// The measured state: every local problem's x0, and node 0 of every trajectory.
  void setInitialState(const VecX& q0, const VecX& v0);
  void setReferences(const std::vector<NodeReference>& references);

  /// One ADMM iteration (the receding-horizon tick); with settings().inner_iterations > 1,
  /// that many ADMM updates on one linearisation of each local problem, recorded as one.
  ConsensusReport iterate();
  /// The same into report, in the storage it has: a tick allocates nothing once warm.
  void iterate(ConsensusReport& report);
  /// Iterates until converged, failed or at max_iterations.
  ConsensusReport solve();
  /// Receding horizon: drops node 0, repeats the last node, shifts the duals (the new last
  /// node's scaled by settings().shifted_dual_scale).
  void shift();
  /// Duals to zero (e.g. after a failure).
  void resetDuals();
  /// Every subsystem solver forgets its internal warm start (multipliers, slacks).
  void resetSolverWarmStarts();
  /// The scaled duals y_i (per subsystem, N + 1 base twists; node 0 unused). Setting them
  /// warm-starts the prices as a receding-horizon run carries them from tick to tick.
  const std::vector<std::vector<Vec6>>& duals() const { return duals_; }
  void setDuals(const std::vector<std::vector<Vec6>>& duals);
  /// The exchanged sensitivities (settings().exchange_sensitivities): per subsystem, N + 1
  /// gradients over its own state (empty before the first iteration). Prices like the
  /// duals: a run that starts near a solved one warm-starts them too. setTrajectory clears
  /// them.
  std::vector<std::vector<VecX>> sensitivities() const;
  void setSensitivities(const std::vector<std::vector<VecX>>& gradients);

 private:
  struct Worker;
  /// same_linearisation: re-solve the local problem's last linearisation with the new
  /// targets (SubsystemSolver::resolveStep) instead of taking a new step.
  void runLocal(int i, bool same_linearisation);
  /// Re-solves: inner passes re-solve each local linearisation with new linear terms, whose
  /// change the engine hands the backend (SubsystemSolver::resolveStep).
  bool reusesLinearisations() const;
  /// Which subsystems each worker solves this iteration (assignment_).
  void assignWorkers();
  /// The worker threads for the subsystems solved in this process.
  void makeWorkerPool();
  bool solvesHere(int i) const { return !transport_ || transport_->solvesHere(i); }
  /// With a transport: every process gets the other processes' local iterates and solve
  /// records of this pass; returns the seconds it took.
  double shareLocalSolves();
  /// messages_[i] packed where subsystem i is solved, shared, and unpacked everywhere else;
  /// returns the seconds it took.
  double exchangeWithOwners(const std::function<void(int, PackedMessage&)>& pack,
                            const std::function<void(int, PackedMessage&)>& unpack);
  void pack(const OcpTrajectory& w, PackedMessage& m) const;
  void unpack(PackedMessage& m, OcpTrajectory& w) const;
  void combine();
  /// The scaled dual update; returns ||r||_2 and fills its norm per node.
  double updateDuals(std::vector<double>& node_residual);
  double updateForceDuals();
  bool hasCopy(std::size_t contact, int subsystem) const;
  /// Exchanged sensitivities: each subsystem's linear cost term from the others' dynamics
  /// multipliers and defect adjoints and the owners' coupling blocks, all at their last
  /// linearisation.
  void exchangeSensitivities();
  /// With a transport: everybody's adjoint products, and the relaxed prices of the
  /// subsystems solved elsewhere.
  void shareAdjointProducts();
  void sharePrices();
  /// Sizes what the exchange needs and tells each subsystem the rows to keep the coupling of.
  void setUpSensitivityExchange();
  /// New prices g relaxed against the current ones (sensitivity_relaxation), then set.
  void relaxPrices(std::vector<std::vector<VecX>>& g);
  /// Subsystem i's prices, anchored at its current iterate.
  void setPrices(std::size_t i, const std::vector<VecX>& gradient);
  void accelerationsFromVelocities();

  std::vector<ConsensusSubsystem> subsystems_;
  std::vector<std::shared_ptr<ConsensusNodeTerm>> terms_;  // per subsystem, in its problem
  std::vector<TargetGradientChange> target_gradient_;      // per subsystem, for its re-solves
  ConsensusSettings settings_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<OcpTrajectory> local_, last_good_;
  std::vector<std::vector<Vec6>> duals_;  // per subsystem, N + 1
  OcpTrajectory consensus_;
  std::vector<int> joint_owner_, contact_owner_;
  std::vector<std::vector<int>> contact_copies_;  // per contact: subsystems with its force
  std::vector<std::vector<VecX>> force_duals_;    // per subsystem, N: 3 per contact
  std::unique_ptr<WorkerPool> pool_;
  std::shared_ptr<ConsensusTransport> transport_;
  std::vector<PackedMessage> messages_;       // per subsystem, the transport's
  std::vector<std::vector<int>> assignment_;  // per worker: the subsystems it solves
  std::vector<Vec6> previous_twist_;
  std::vector<int> base_owners_;                 // consensus base twist of the last iterate
  std::vector<std::vector<int>> dof_slot_;       // per subsystem, full dof -> own dof index (-1)
  std::vector<std::vector<int>> coupling_slot_;  // per subsystem, full row -> its coupling block's row
  // With the exchange: per subsystem, OcpProblem::pricedRows() (structural) and the dynamics
  // multipliers' storage (one each: their sizes differ, a shared one would be reallocated).
  std::vector<std::vector<int>> priced_rows_;
  std::vector<std::vector<VecX>> multipliers_by_subsystem_;
  // Scratch of exchangeSensitivities() and assignWorkers(), kept between iterations.
  std::vector<std::vector<VecX>> price_scratch_;
  /// Per subsystem j and node k, j's adjoint times its dynamics multipliers on its priced
  /// rows (empty before j's first linearisation): what the others' prices are made of.
  std::vector<std::vector<VecX>> adjoint_times_nu_;
  /// The exchange's share of exchangeSensitivities' time in this iteration [s].
  double sensitivity_exchange_seconds_ = 0.0;
  std::vector<int> order_scratch_;
  std::vector<double> load_scratch_;
};

}  // namespace dwmpc
