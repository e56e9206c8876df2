#include <chrono>
#include <cmath>
#include <ctime>
#include <dwmpc/subsystems/consensus_engine.hpp>
#include <dwmpc/subsystems/consensus_terms.hpp>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace dwmpc {

const char* toString(ConsensusStatus status) {
  switch (status) {
    case ConsensusStatus::Converged:
      return "converged";
    case ConsensusStatus::IterationTaken:
      return "iteration taken";
    case ConsensusStatus::MaxIterations:
      return "max iterations";
    case ConsensusStatus::SubsystemFailed:
      return "subsystem failed";
  }
  return "unknown";
}

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// CPU time of the calling thread [s].
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

bool finite(const OcpTrajectory& w) {
  for (const auto* set : {&w.q, &w.v, &w.tau, &w.lambda})
    for (const VecX& x : *set)
      if (!x.allFinite()) return false;
  return true;
}

template <class T>
void shiftVector(std::vector<T>& x) {
  if (x.size() < 2) return;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) x[k] = x[k + 1];
}

void shiftTrajectory(OcpTrajectory& w) {
  shiftVector(w.q);
  shiftVector(w.v);
  shiftVector(w.tau);
  shiftVector(w.lambda);
  shiftVector(w.a);
}

/// The consensus terms of a problem: those an earlier engine on it added, or new ones.
std::shared_ptr<ConsensusNodeTerm> termsOf(OcpProblem& problem) {
  for (const auto& term : problem.nodeTerms())
    if (auto consensus = std::dynamic_pointer_cast<ConsensusNodeTerm>(term)) return consensus;
  auto consensus = std::make_shared<ConsensusNodeTerm>();
  problem.addNodeTerm(consensus);
  return consensus;
}

}  // namespace

/// What one subsystem's task reports back from its worker thread.
struct ConsensusEngine::Worker {
  SolverStatus status = SolverStatus::NotSetUp;
  double seconds = 0.0;       // CPU time of the local solve
  double wall_seconds = 0.0;  // its wall clock
  double violation = 0.0;
  std::string failure;
};

ConsensusEngine::ConsensusEngine(std::vector<ConsensusSubsystem> subsystems, ConsensusSettings settings)
    : subsystems_(std::move(subsystems)), settings_(settings) {
  if (subsystems_.empty()) throw std::invalid_argument("ConsensusEngine: no subsystems");
  const OcpProblem& first = *subsystems_.front().problem;
  const RobotModel& model = first.model();
  joint_owner_.assign(model.nj, -1);
  contact_owner_.assign(first.contactFrames().size(), -1);
  for (std::size_t i = 0; i < subsystems_.size(); ++i) {
    const ConsensusSubsystem& s = subsystems_[i];
    if (!s.problem || !s.solver)
      throw std::invalid_argument("ConsensusEngine: subsystem '" + s.name + "' is incomplete");
    if (&s.problem->model() != &model || s.problem->horizon() != first.horizon() ||
        s.problem->contactFrames() != first.contactFrames())
      throw std::invalid_argument("ConsensusEngine: subsystem '" + s.name +
                                  "' is not built on the same model, horizon and contacts");
    for (int j : s.problem->ownJoints()) {
      if (joint_owner_[j] >= 0)
        throw std::invalid_argument("ConsensusEngine: joint " + model.bodies[j + 1].joint_name +
                                    " is in two subsystems");
      joint_owner_[j] = static_cast<int>(i);
    }
    for (int c : s.problem->ownContacts()) {
      if (contact_owner_[c] >= 0)
        throw std::invalid_argument("ConsensusEngine: a contact is in two subsystems");
      contact_owner_[c] = static_cast<int>(i);
    }
    contact_copies_.resize(contact_owner_.size());
    for (int c : s.problem->forceContacts()) contact_copies_[c].push_back(static_cast<int>(i));
    workers_.push_back(std::make_unique<Worker>());
    if (s.problem->ownsBase() || model.nbase_v == 0) base_owners_.push_back(static_cast<int>(i));
  }
  if (base_owners_.empty())
    throw std::invalid_argument("ConsensusEngine: no subsystem owns the floating base");
  for (std::size_t j = 0; j < joint_owner_.size(); ++j)
    if (joint_owner_[j] < 0)
      throw std::invalid_argument("ConsensusEngine: joint " + model.bodies[j + 1].joint_name +
                                  " is in no subsystem");
  for (int owner : contact_owner_)
    if (owner < 0) throw std::invalid_argument("ConsensusEngine: a contact is in no subsystem");
  const int n = static_cast<int>(subsystems_.size());
  makeWorkerPool();
  local_.resize(n);
  last_good_.resize(n);
  target_gradient_.resize(n);
  duals_.assign(n, std::vector<Vec6>(first.horizon() + 1, Vec6::Zero()));
  force_duals_.assign(n, std::vector<VecX>(first.horizon(), VecX::Zero(3 * contact_owner_.size())));
  // The weights and shares of the consensus terms follow from the settings and the split;
  // the iterations only move the targets.
  for (int i = 0; i < n; ++i) {
    terms_.push_back(termsOf(*subsystems_[i].problem));
    ConsensusTerms& ct = terms_.back()->terms;
    ct.active = n > 1 || settings_.sigma > 0.0;
    ct.rho << Vec3::Constant(settings_.rho_linear), Vec3::Constant(settings_.rho_angular);
    if (base_owners_.size() == 1) ct.rho.setZero();  // the base has a single owner
    ct.sigma = settings_.sigma;
    ct.rho_force = settings_.rho_force;
    const bool share = settings_.share_costs && ct.active;
    CostShares shares;
    shares.base = share && subsystems_[i].problem->ownsBase() ? 1.0 / base_owners_.size() : 1.0;
    shares.force.resize(contact_copies_.size());
    for (std::size_t c = 0; c < contact_copies_.size(); ++c)
      shares.force[c] = share ? 1.0 / contact_copies_[c].size() : 1.0;
    subsystems_[i].problem->setCostShares(std::move(shares));
  }
  dof_slot_.assign(n, std::vector<int>(model.nv, -1));
  for (int i = 0; i < n; ++i) {
    const auto& dofs = subsystems_[i].problem->dofs();
    for (std::size_t s = 0; s < dofs.size(); ++s) dof_slot_[i][dofs[s]] = static_cast<int>(s);
  }
  if (settings_.exchange_sensitivities && n > 1) setUpSensitivityExchange();
}

ConsensusEngine::~ConsensusEngine() = default;

void ConsensusEngine::makeWorkerPool() {
  int here = 0;
  for (std::size_t i = 0; i < subsystems_.size(); ++i) here += solvesHere(static_cast<int>(i));
  const int cpus = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = !settings_.parallel     ? 1
                      : settings_.threads > 0 ? settings_.threads
                                              : std::min(std::max(here, 1), cpus);
  pool_ = std::make_unique<WorkerPool>(std::min(workers, std::max(here, 1)), settings_.pin_threads);
  assignment_.assign(pool_->size(), {});
}

void ConsensusEngine::setTransport(std::shared_ptr<ConsensusTransport> transport) {
  transport_ = std::move(transport);
  messages_.resize(subsystems_.size());
  makeWorkerPool();
}

void ConsensusEngine::pack(const OcpTrajectory& w, PackedMessage& m) const {
  for (const auto* set : {&w.q, &w.v, &w.tau, &w.lambda, &w.a}) {
    m.put(static_cast<double>(set->size()));
    for (const VecX& x : *set) m.put(x);
  }
}

void ConsensusEngine::unpack(PackedMessage& m, OcpTrajectory& w) const {
  for (auto* set : {&w.q, &w.v, &w.tau, &w.lambda, &w.a}) {
    if (m.takeDouble() != static_cast<double>(set->size()))
      throw std::runtime_error("consensus transport: a trajectory of another horizon arrived");
    for (VecX& x : *set) m.take(x);
  }
}

double ConsensusEngine::exchangeWithOwners(const std::function<void(int, PackedMessage&)>& pack,
                                           const std::function<void(int, PackedMessage&)>& unpack) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = static_cast<int>(subsystems_.size());
  for (int i = 0; i < n; ++i) {
    messages_[i].clear();
    if (solvesHere(i)) pack(i, messages_[i]);
  }
  transport_->shareFromOwners(messages_);
  for (int i = 0; i < n; ++i) {
    if (solvesHere(i)) continue;
    messages_[i].rewind();
    unpack(i, messages_[i]);
  }
  return secondsSince(t0);
}

double ConsensusEngine::shareLocalSolves() {
  return exchangeWithOwners(
      [this](int i, PackedMessage& m) {
        const Worker& wk = *workers_[i];
        m.put(static_cast<double>(static_cast<int>(wk.status)));
        m.put(wk.seconds);
        m.put(wk.wall_seconds);
        m.put(wk.violation);
        m.put(wk.failure);
        pack(local_[i], m);
      },
      [this](int i, PackedMessage& m) {
        Worker& wk = *workers_[i];
        wk.status = static_cast<SolverStatus>(static_cast<int>(m.takeDouble()));
        wk.seconds = m.takeDouble();
        wk.wall_seconds = m.takeDouble();
        wk.violation = m.takeDouble();
        wk.failure = m.takeString();
        last_good_[i] = local_[i];  // as runLocal keeps it where the subsystem is solved
        unpack(m, local_[i]);
      });
}

void ConsensusEngine::setTrajectory(const OcpTrajectory& w, bool keep_duals) {
  for (auto& t : terms_) t->terms.sensitivity_gradient.clear();
  consensus_ = w;
  if (transport_) {  // every process starts from the root's plan, to the last bit
    PackedMessage& m = messages_.front();
    m.clear();
    if (transport_->isRoot()) pack(w, m);
    transport_->broadcastFromRoot(m);
    m.rewind();
    unpack(m, consensus_);
  }
  accelerationsFromVelocities();
  for (auto& l : local_) l = consensus_;
  last_good_ = local_;
  if (!keep_duals) resetDuals();
}

void ConsensusEngine::resetDuals() {
  for (auto& y : duals_)
    for (auto& yk : y) yk.setZero();
  for (auto& y : force_duals_)
    for (auto& yk : y) yk.setZero();
}

void ConsensusEngine::resetSolverWarmStarts() {
  for (auto& s : subsystems_) s.solver->resetWarmStart();
}

void ConsensusEngine::setDuals(const std::vector<std::vector<Vec6>>& duals) {
  if (duals.size() != duals_.size() || duals.front().size() != duals_.front().size())
    throw std::invalid_argument("ConsensusEngine::setDuals: expected one dual per subsystem and node");
  duals_ = duals;
}

void ConsensusEngine::setInitialState(const VecX& q0, const VecX& v0) {
  for (auto& s : subsystems_) s.problem->setInitialState(q0, v0);
  // Node 0 is the measured state for everyone: the other subsystems' joints there are
  // parameters of each local problem and must be the measurement, not last tick's
  // prediction of it.
  if (consensus_.q.empty()) return;
  consensus_.q[0] = q0;
  consensus_.v[0] = v0;
  for (auto& l : local_) {
    l.q[0] = q0;
    l.v[0] = v0;
  }
}

void ConsensusEngine::setReferences(const std::vector<NodeReference>& references) {
  for (auto& s : subsystems_) s.problem->setReferences(references);
}

void ConsensusEngine::runLocal(int i, bool same_linearisation) {
  Worker& wk = *workers_[i];
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = threadCpuSeconds();
  ConsensusSubsystem& s = subsystems_[i];
  OcpProblem& p = *s.problem;
  OcpTrajectory& w = local_[i];
  const RobotModel& model = p.model();
  const int N = p.horizon();
  last_good_[i] = w;  // before anything changes, so that a failure restores it exactly
  // Parameters from iterate n: the other subsystems' joints, accelerations and forces.
  const int nbq = model.nbase_q, nbv = model.nbase_v;
  for (int k = 0; k <= N; ++k) {
    if (!p.ownsBase()) {  // the base moves as the consensus says
      w.q[k].head(nbq) = consensus_.q[k].head(nbq);
      w.v[k].head(nbv) = consensus_.v[k].head(nbv);
      if (k < N) w.a[k].head(nbv) = consensus_.a[k].head(nbv);
    }
    for (int j = 0; j < model.nj; ++j) {
      if (joint_owner_[j] == i) continue;
      const Body& b = model.bodies[j + 1];
      w.q[k][b.idx_q] = consensus_.q[k][b.idx_q];
      w.v[k][b.idx_v] = consensus_.v[k][b.idx_v];
      if (k < N) {
        w.a[k][b.idx_v] = consensus_.a[k][b.idx_v];
        w.tau[k][j] = consensus_.tau[k][j];
      }
    }
    if (k < N)
      for (std::size_t c = 0; c < contact_owner_.size(); ++c)
        if (!hasCopy(c, i)) w.lambda[k].segment<3>(3 * c) = consensus_.lambda[k].segment<3>(3 * c);
  }
  // Targets of the consensus and proximal terms (their weights are set once).
  ConsensusTerms& ct = terms_[i]->terms;
  ct.base_twist_target.resize(N + 1);
  for (int k = 0; k <= N; ++k) ct.base_twist_target[k] = consensus_.v[k].head<6>() - duals_[i][k];
  if (ct.sigma > 0.0 && !same_linearisation) {  // the anchor stays for a re-solve
    ct.proximal_q = w.q;
    ct.proximal_v = w.v;
  }
  // Shared forces: every copy towards the average of the copies.
  ct.force_target.resize(N);
  for (int k = 0; k < N; ++k) ct.force_target[k] = consensus_.lambda[k] - force_duals_[i][k];

  wk.failure.clear();
  try {
    if (settings_.local_solve) {
      wk.status = s.solver->solve(w);
    } else if (same_linearisation) {
      // Pass 0 of this iteration kept the point (reusesLinearisations: same_linearisation
      // only comes with inner passes over several subsystems).
      wk.status = s.solver->resolveStep(w, target_gradient_[i].change(*terms_[i], p));
    } else {
      if (reusesLinearisations()) target_gradient_[i].keep(*terms_[i], p, w);
      wk.status = s.solver->rtiStep(w);
    }
    wk.violation = s.solver->statistics().violation;
    if (isFailure(wk.status))
      wk.failure = toString(wk.status);
    else if (!finite(w)) {
      wk.status = SolverStatus::NumericalError;
      wk.failure = "the solver returned a non-finite iterate";
    }
  } catch (const std::exception& e) {
    wk.status = SolverStatus::NumericalError;
    wk.failure = std::string("exception: ") + e.what();
  }
  if (!wk.failure.empty()) {
    // Keep the last good plan; the solver's warm start (slacks, multipliers, barrier) came
    // from the failed step, so it starts afresh from that plan.
    w = last_good_[i];
    s.solver->resetWarmStart();
  }
  wk.seconds = threadCpuSeconds() - cpu0;
  wk.wall_seconds = secondsSince(t0);
}

void ConsensusEngine::combine() {
  const OcpProblem& p0 = *subsystems_.front().problem;
  const RobotModel& model = p0.model();
  const int N = p0.horizon();
  const int nb = model.nbase_v;
  for (int k = 0; k <= N; ++k) {
    if (nb == 6) {
      // The consensus is the average over the base owners (the ADMM z-update once the
      // scaled duals sum to zero).
      Vec3 p = Vec3::Zero();
      Vec6 twist = Vec6::Zero();
      Eigen::Vector4d quat = Eigen::Vector4d::Zero();
      const Eigen::Vector4d ref = local_[base_owners_.front()].q[k].segment<4>(3);
      const double wi = 1.0 / base_owners_.size();
      for (int i : base_owners_) {
        const OcpTrajectory& l = local_[i];
        p += wi * l.q[k].head<3>();
        twist += wi * l.v[k].head<6>();
        const Eigen::Vector4d qi = l.q[k].segment<4>(3);
        quat += wi * (qi.dot(ref) < 0 ? -qi : qi);  // same hemisphere before averaging
      }
      consensus_.q[k].head<3>() = p;
      consensus_.q[k].segment<4>(3) = quat.normalized();
      consensus_.v[k].head<6>() = twist;
    }
    for (int j = 0; j < model.nj; ++j) {
      const Body& b = model.bodies[j + 1];
      const OcpTrajectory& owner = local_[joint_owner_[j]];
      consensus_.q[k][b.idx_q] = owner.q[k][b.idx_q];
      consensus_.v[k][b.idx_v] = owner.v[k][b.idx_v];
      if (k < N) consensus_.tau[k][j] = owner.tau[k][j];
    }
    if (k < N) {
      for (std::size_t c = 0; c < contact_copies_.size(); ++c) {
        Vec3 f = Vec3::Zero();
        for (int i : contact_copies_[c]) f += local_[i].lambda[k].segment<3>(3 * c);
        consensus_.lambda[k].segment<3>(3 * c) = f / static_cast<double>(contact_copies_[c].size());
      }
    }
  }
  accelerationsFromVelocities();
}

void ConsensusEngine::accelerationsFromVelocities() {
  // The others' accelerations are parameters of each local problem: consistent with the
  // velocities of the consensus.
  const OcpProblem& p0 = *subsystems_.front().problem;
  const int N = p0.horizon();
  consensus_.a.resize(N);
  for (int k = 0; k < N; ++k) consensus_.a[k] = (consensus_.v[k + 1] - consensus_.v[k]) / p0.dt()[k];
}

double ConsensusEngine::updateForceDuals() {
  const int N = subsystems_.front().problem->horizon();
  double sum = 0.0;
  for (std::size_t c = 0; c < contact_copies_.size(); ++c) {
    if (contact_copies_[c].size() < 2) continue;
    for (int i : contact_copies_[c]) {
      for (int k = 0; k < N; ++k) {
        const Vec3 r = local_[i].lambda[k].segment<3>(3 * c) - consensus_.lambda[k].segment<3>(3 * c);
        if (settings_.rho_force > 0.0) force_duals_[i][k].segment<3>(3 * c) += r;  // no pull, no price
        sum += r.squaredNorm();
      }
    }
  }
  return std::sqrt(sum);
}

bool ConsensusEngine::hasCopy(std::size_t contact, int subsystem) const {
  const auto& copies = contact_copies_[contact];
  return std::find(copies.begin(), copies.end(), subsystem) != copies.end();
}

double ConsensusEngine::updateDuals(std::vector<double>& node_residual) {
  const int N = subsystems_.front().problem->horizon();
  node_residual.assign(N + 1, 0.0);
  if (subsystems_.front().problem->model().nbase_v != 6) return 0.0;
  for (int i : base_owners_) {
    for (int k = 1; k <= N; ++k) {
      const Vec6 r = local_[i].v[k].head<6>() - consensus_.v[k].head<6>();
      duals_[i][k] += r;
      node_residual[k] += r.squaredNorm();
    }
  }
  double sum = 0.0;
  for (double& r : node_residual) {
    sum += r;
    r = std::sqrt(r);
  }
  return std::sqrt(sum);
}

void ConsensusEngine::assignWorkers() {
  // Longest processing time first: each subsystem, by its last solve time, to the least
  // loaded worker. The first iteration (no times yet) deals them out in order.
  std::vector<int>& order = order_scratch_;
  order.resize(subsystems_.size());
  std::iota(order.begin(), order.end(), 0);
  // Ties in their order: stable_sort's result, without its temporary buffer.
  std::sort(order.begin(), order.end(), [this](int a, int b) {
    const double ta = workers_[a]->seconds, tb = workers_[b]->seconds;
    return ta > tb || (ta == tb && a < b);
  });
  std::vector<double>& load = load_scratch_;
  load.assign(assignment_.size(), 0.0);
  for (auto& a : assignment_) a.clear();
  for (int i : order) {
    if (!solvesHere(i)) continue;
    const auto w = std::min_element(load.begin(), load.end()) - load.begin();
    assignment_[w].push_back(i);
    load[w] += std::max(workers_[i]->seconds, 1e-9);
  }
}

bool ConsensusEngine::reusesLinearisations() const {
  return settings_.inner_iterations > 1 && subsystems_.size() > 1 && !settings_.local_solve;
}

ConsensusReport ConsensusEngine::iterate() {
  ConsensusReport report;
  iterate(report);
  return report;
}

void ConsensusEngine::iterate(ConsensusReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  if (consensus_.q.empty()) throw std::logic_error("ConsensusEngine::iterate: call setTrajectory first");
  report.failed_subsystem.clear();
  report.failure.clear();
  report.iterations = 1;
  report.history.resize(1);  // the record's storage is the caller's, kept from call to call
  ConsensusIteration& rec = report.history.front();
  const std::size_t count = subsystems_.size();
  rec.residual = rec.force_residual = rec.slowest_seconds = rec.exchange_seconds = 0.0;
  rec.node_residual.clear();
  rec.subsystem_seconds.assign(count, 0.0);
  rec.subsystem_wall_seconds.assign(count, 0.0);
  rec.subsystem_violation.assign(count, 0.0);
  rec.subsystem_status.assign(count, SolverStatus::NotSetUp);
  // The first pass linearises every local problem; later passes re-solve the same
  // linearisations with the duals and consensus the pass before left.
  // One subsystem has no consensus to update: its re-solve would repeat its step.
  const int passes = count > 1 ? settings_.inner_iterations : 1;
  report.status = ConsensusStatus::IterationTaken;
  for (int pass = 0; pass < passes; ++pass) {
    assignWorkers();
    pool_->run([this, pass](int w) {
      for (int i : assignment_[w]) runLocal(i, pass > 0);
    });
    if (transport_) rec.exchange_seconds += shareLocalSolves();
    for (std::size_t i = 0; i < count; ++i) {
      const Worker& wk = *workers_[i];
      rec.subsystem_seconds[i] += wk.seconds;
      rec.subsystem_wall_seconds[i] += wk.wall_seconds;
      if (pass == 0) rec.subsystem_violation[i] = wk.violation;  // at the linearisation point
      rec.subsystem_status[i] = wk.status;
      if (!wk.failure.empty()) {
        report.failed_subsystem += (report.failed_subsystem.empty() ? "" : ", ") + subsystems_[i].name;
        report.failure += (report.failure.empty() ? "" : "; ") + subsystems_[i].name + ": " + wk.failure;
      }
    }
    if (!report.failed_subsystem.empty()) {
      // Keep the last good iterate everywhere: a half-updated consensus would mix iterates.
      local_ = last_good_;
      report.status = ConsensusStatus::SubsystemFailed;
      rec.residual = rec.force_residual = std::nan("");
      break;
    }
    combine();
    rec.residual = updateDuals(rec.node_residual);
    rec.force_residual = updateForceDuals();
  }
  if (settings_.exchange_sensitivities && count > 1 && report.status == ConsensusStatus::IterationTaken) {
    exchangeSensitivities();
    rec.exchange_seconds += sensitivity_exchange_seconds_;
  }
  for (double t : rec.subsystem_seconds) rec.slowest_seconds = std::max(rec.slowest_seconds, t);
  rec.wall_seconds = secondsSince(t0);
}

ConsensusReport ConsensusEngine::solve() {
  ConsensusReport total;
  for (int it = 0; it < settings_.max_iterations; ++it) {
    ConsensusReport one = iterate();
    total.history.push_back(one.history.front());
    total.iterations = it + 1;
    if (one.status == ConsensusStatus::SubsystemFailed) {
      total.status = one.status;
      total.failed_subsystem = one.failed_subsystem;
      total.failure = one.failure;
      return total;
    }
    const ConsensusIteration& rec = total.history.back();
    const bool forces_agree = settings_.rho_force == 0.0 || rec.force_residual < settings_.force_tolerance;
    if (rec.residual < settings_.tolerance && forces_agree &&
        rec.worstViolation() <= settings_.local_violation_tolerance) {
      total.status = ConsensusStatus::Converged;
      return total;
    }
  }
  total.status = ConsensusStatus::MaxIterations;
  return total;
}

void ConsensusEngine::shift() {
  const int N = subsystems_.front().problem->horizon();
  // The repeated last node is not dynamically consistent with the repeated last control:
  // each subsystem rolls its own coordinates forward over the last interval, so that one
  // bad node does not cut the next Newton step short.
  for (std::size_t i = 0; i < local_.size(); ++i) {
    shiftTrajectory(local_[i]);
    subsystems_[i].problem->rollout(local_[i], N - 1);
    subsystems_[i].solver->shiftWarmStart(1);
  }
  combine();  // the consensus follows from the shifted local iterates
  for (auto& y : duals_) {
    shiftVector(y);
    if (y.size() >= 2) y.back() *= settings_.shifted_dual_scale;
  }
  for (auto& y : force_duals_) shiftVector(y);
  for (auto& t : terms_) {  // the sensitivities move with the plans they priced
    ConsensusTerms& ct = t->terms;
    shiftVector(ct.sensitivity_gradient);
    shiftVector(ct.sensitivity_q);
    shiftVector(ct.sensitivity_v);
    shiftVector(ct.sensitivity_lambda);
  }
}

}  // namespace dwmpc
