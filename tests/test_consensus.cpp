// The consensus engine: its one-subsystem case is the centralised RTI step, the front/back
// split converges near the centralised solution, backends can be mixed, and a failing
// subsystem is reported by name while the last good iterate is kept.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/ocp/trajectory_deviation.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <dwmpc/subsystems/worker_pool.hpp>
#include <limits>
#include <set>
#include <sqp_solver.hpp>
#include <thread>

#include "consensus_test_case.hpp"
#include "test_helpers.hpp"

using namespace dwmpc;
using namespace dwmpc::consensus_test;

namespace {

/// A backend that misbehaves in a chosen way after a number of good steps.
class FaultySolver : public SubsystemSolver {
 public:
  enum class Fault { NaN, Status, Throw };
  FaultySolver(Fault fault, int good_steps) : fault_(fault), good_(good_steps) {}
  std::string name() const override { return "faulty"; }
  void setOptions(const SolverOptions&) override {}
  void setup(StageNlp& p) override { inner_.setup(p); }
  SolverStatus rtiStep(OcpTrajectory& w) override {
    if (good_-- > 0) return inner_.rtiStep(w);
    switch (fault_) {
      case Fault::NaN:
        w.q[3][7] = std::numeric_limits<double>::quiet_NaN();
        return SolverStatus::StepTaken;
      case Fault::Status:
        w.v[2].setConstant(1e9);  // garbage that must not leak into the consensus
        return SolverStatus::LinearSolveFailed;
      case Fault::Throw:
        throw std::runtime_error("out of memory (pretend)");
    }
    return SolverStatus::NumericalError;
  }
  SolverStatus solve(OcpTrajectory& w) override { return rtiStep(w); }
  void resetWarmStart() override {
    ++resets;
    inner_.resetWarmStart();
  }
  const SolverStatistics& statistics() const override { return inner_.statistics(); }
  int resets = 0;

 private:
  Fault fault_;
  int good_;
  sqp::SqpSolver inner_;
};

}  // namespace

TEST(WorkerPool, RunsEveryTaskOnceAndInParallel) {
  for (int workers : {1, 3}) {
    WorkerPool pool(workers, false);
    std::atomic<int> calls{0};
    std::vector<std::thread::id> ids(workers);
    for (int round = 0; round < 50; ++round)
      pool.run([&](int i) {
        ids[i] = std::this_thread::get_id();
        ++calls;
      });
    EXPECT_EQ(calls.load(), 50 * workers);
    EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(), static_cast<std::size_t>(workers));
  }
}

TEST(ConsensusEngine, OneSubsystemIsTheCentralisedRtiStep) {
  Case s("problems/quadruped_stand.toml", "splits/centralized.toml");
  OcpProblem& whole = *s.built.ocp;
  sqp::SqpSolver direct;
  direct.setup(whole);
  OcpTrajectory w_direct = s.built.initial_guess;

  auto local = makeLocalProblem(whole, s.split.subsystems.front());
  sqp::SqpSolver via_engine;
  via_engine.setup(*local);
  ConsensusSettings settings;
  settings.sigma = 0.0;  // no proximal term: the plain Newton step
  ConsensusEngine engine({ConsensusSubsystem{"whole_body", local.get(), &via_engine}}, settings);
  engine.setTrajectory(s.built.initial_guess);
  for (int it = 0; it < 3; ++it) {
    ASSERT_EQ(direct.rtiStep(w_direct), SolverStatus::StepTaken);
    const ConsensusReport r = engine.iterate();
    ASSERT_EQ(r.status, ConsensusStatus::IterationTaken);
    EXPECT_EQ(r.history.front().residual, 0.0);  // nobody to disagree with
    const TrajectoryDeviation dev = maxDeviation(*s.built.model, engine.trajectory(), w_direct);
    EXPECT_LT(dev.base_position, 1e-12);
    EXPECT_LT(dev.joints, 1e-12);
  }
}

TEST(ConsensusEngine, ResidualPerNodeIsEachNodesDisagreement) {
  // From a start the subsystems disagree about, each node's residual is the norm over the
  // subsystems of their base twist's distance from the consensus at that node, and the
  // nodes' squares add up to the whole residual.
  Case s("problems/quadruped_trot.toml", "splits/quadruped_front_back.toml");
  SolverRegistry registry;
  DistributedProblem d = makeDistributed(*s.built.ocp, s.split, registry);
  d.engine->setTrajectory(s.built.initial_guess);
  const ConsensusReport r = d.engine->iterate();
  ASSERT_EQ(r.status, ConsensusStatus::IterationTaken);
  const ConsensusIteration& rec = r.history.front();
  const int N = s.built.ocp->horizon();
  ASSERT_EQ(static_cast<int>(rec.node_residual.size()), N + 1);
  EXPECT_EQ(rec.node_residual[0], 0.0);  // the measured state
  ASSERT_GT(rec.residual, 1e-3);
  double sum = 0.0;
  const OcpTrajectory& z = d.engine->trajectory();
  for (int k = 1; k <= N; ++k) {
    double expected = 0.0;
    for (std::size_t i = 0; i < d.problems.size(); ++i)
      expected +=
          (d.engine->localTrajectory(static_cast<int>(i)).v[k].head<6>() - z.v[k].head<6>()).squaredNorm();
    EXPECT_NEAR(rec.node_residual[k], std::sqrt(expected), 1e-12 * (1.0 + rec.residual)) << "node " << k;
    sum += rec.node_residual[k] * rec.node_residual[k];
  }
  EXPECT_NEAR(std::sqrt(sum), rec.residual, 1e-12 * rec.residual);
}

TEST(ConsensusEngine, FrontBackConvergesNearTheCentralisedSolution) {
  Case s("problems/quadruped_trot.toml", "splits/quadruped_front_back.toml");
  const OcpTrajectory central = s.centralSolution();
  SolverRegistry registry;
  DistributedProblem d = makeDistributed(*s.built.ocp, s.split, registry);
  d.engine->setTrajectory(central);
  const ConsensusReport r = d.engine->solve();
  ASSERT_EQ(r.status, ConsensusStatus::Converged) << r.iterations << " iterations";
  EXPECT_LT(r.history.back().residual, 1e-3);
  // With shared contact forces and shared costs the local costs add up to the centralised
  // one; what remains is the coupling through the parameters (the others' joints in the
  // base rows): measured 1.0 mm and 0.014 rad.
  const TrajectoryDeviation dev = maxDeviation(*s.built.model, d.engine->trajectory(), central);
  EXPECT_LT(dev.base_position, 2e-3);
  EXPECT_LT(dev.joints, 0.02);
  // Every local iterate is dynamically consistent with the consensus it was given.
  for (const auto& rec : r.history.back().subsystem_violation) EXPECT_LT(rec, 1e-4);
}

// Exchanged sensitivities price each subsystem's effect on the others' dynamics, which
// the parameters hide from it: the fixed point is then the centralised one. Compared with
// the centralised real-time iteration's fixed point at the same barrier (mu_rti), both
// converged to round-off from the centralised solution, measured: 0.03 mm and 1.1e-4 rad
// apart with them (the barrier terms of the inequalities that both subsystems carry, the
// shared forces' friction pyramids, remain), 1.1 mm and 0.012 rad without.
TEST(ConsensusEngine, ExchangedSensitivitiesMakeTheFixedPointTheCentralisedOne) {
  Case s("problems/quadruped_trot.toml", "splits/quadruped_front_back.toml");
  const OcpTrajectory central = s.centralSolution();
  // The reference: the centralised real-time iteration's own fixed point, at the same
  // barrier (mu_rti) as the local steps.
  SplitConfig whole = loadSplitConfig(configPath("splits/centralized.toml"));
  resolveSplit(whole, *s.built.model, s.config.contacts);
  SolverRegistry whole_registry;
  DistributedProblem c = makeDistributed(*s.built.ocp, whole, whole_registry);
  c.engine->setTrajectory(central);
  for (int it = 0; it < 100; ++it) c.engine->iterate();
  const OcpTrajectory reference = c.engine->trajectory();
  auto converged = [&](bool exchange, std::vector<std::vector<VecX>>* prices) {
    SplitConfig split = s.split;
    split.consensus.exchange_sensitivities = exchange;
    split.consensus.sensitivity_relaxation = 1.0;
    SolverRegistry registry;
    DistributedProblem d = makeDistributed(*s.built.ocp, split, registry);
    d.engine->setTrajectory(central);
    double residual = 0.0;
    for (int it = 0; it < 150; ++it) {
      const ConsensusReport r = d.engine->iterate();
      EXPECT_EQ(r.status, ConsensusStatus::IterationTaken);
      residual = r.history.front().residual;
    }
    EXPECT_LT(residual, 1e-6);
    if (prices) {
      *prices = d.engine->sensitivities();
      EXPECT_THROW(d.engine->setSensitivities({prices->front()}), std::invalid_argument);
    }
    return maxDeviation(*s.built.model, d.engine->trajectory(), reference);
  };
  std::vector<std::vector<VecX>> prices;
  const TrajectoryDeviation with = converged(true, &prices), without = converged(false, nullptr);
  EXPECT_LT(with.base_position, 1e-4);
  EXPECT_LT(with.joints, 1e-3);
  EXPECT_GT(without.joints, 10.0 * with.joints);  // what the exchange changes
  // Every subsystem got prices along the horizon.
  ASSERT_EQ(prices.size(), 2u);
  for (const auto& p : prices) {
    ASSERT_EQ(static_cast<int>(p.size()), s.built.ocp->horizon() + 1);
    EXPECT_GT(p[10].cwiseAbs().maxCoeff(), 0.0);
  }
}

// Exchanging sensitivities needs every backend's dynamics multipliers: a backend without
// them is named, with the split file and the setting, when the split is built.
TEST(ConsensusEngine, ExchangedSensitivitiesNeedEveryBackendsMultipliers) {
  Case s("problems/quadruped_trot.toml", "splits/quadruped_front_back.toml");
  ASSERT_TRUE(s.split.consensus.exchange_sensitivities);  // as shipped
  s.split.subsystems[1].backend = "nlopt";                // SLSQP reports no multipliers
  s.split.subsystems[1].options = {{"max_nodes", 100L}};  // built, never solved here
  SolverRegistry registry;
  try {
    makeDistributed(*s.built.ocp, s.split, registry);
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("quadruped_front_back.toml: consensus.exchange_sensitivities"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("'hind' uses backend nlopt"), std::string::npos) << msg;
  }
  // Ipopt provides them: front on sqp, hind on Ipopt builds.
  s.split.subsystems[1].backend = "ipopt";
  s.split.subsystems[1].options.clear();
  EXPECT_NO_THROW(makeDistributed(*s.built.ocp, s.split, registry));
}

TEST(ConsensusEngine, TheThreadScheduleDoesNotChangeTheIterates) {
  // Each local step reads only iterate n, so one worker, two workers sharing three
  // subsystems, and a thread each give the same iterates, bit for bit.
  Case s("problems/quadruped_arm_trot.toml", "splits/quadruped_arm_three.toml");
  const OcpTrajectory start = s.built.initial_guess;
  std::vector<OcpTrajectory> results;
  for (int threads : {1, 2, 3}) {
    SplitConfig split = s.split;
    split.consensus.threads = threads;
    SolverRegistry registry;
    DistributedProblem d = makeDistributed(*s.built.ocp, split, registry);
    d.engine->setTrajectory(start);
    for (int i = 0; i < 4; ++i) ASSERT_EQ(d.engine->iterate().status, ConsensusStatus::IterationTaken);
    results.push_back(d.engine->trajectory());
  }
  for (std::size_t r = 1; r < results.size(); ++r)
    for (int k = 0; k <= s.built.ocp->horizon(); ++k) {
      EXPECT_EQ(results[r].q[k], results[0].q[k]) << "threads " << r + 1 << ", node " << k;
      EXPECT_EQ(results[r].v[k], results[0].v[k]) << "threads " << r + 1 << ", node " << k;
    }
}

namespace {
/// Every array of two evaluations, bit for bit.
void expectSameEvaluation(const OcpEvaluation& a, const OcpEvaluation& b, const std::string& where) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << where;
  EXPECT_EQ(a.cost, b.cost) << where;
  EXPECT_EQ(a.initial_defect, b.initial_defect) << where;
  for (std::size_t k = 0; k < a.nodes.size(); ++k) {
    const NodeEvaluation &x = a.nodes[k], &y = b.nodes[k];
    const std::string at = where + ", node " + std::to_string(k);
    EXPECT_EQ(x.gradient, y.gradient) << at;
    EXPECT_EQ(x.hessian, y.hessian) << at;
    EXPECT_EQ(x.defect, y.defect) << at;
    EXPECT_EQ(x.defect_z, y.defect_z) << at;
    ASSERT_EQ(x.c.size(), y.c.size()) << at;
    EXPECT_EQ(VecX(x.c), VecX(y.c)) << at;
    EXPECT_EQ(VecX(x.lower), VecX(y.lower)) << at;
    EXPECT_EQ(MatX(x.c_z), MatX(y.c_z)) << at;
  }
}
}  // namespace

TEST(OcpData, ThreadsEvaluateOneProblemIntoDataOfTheirOwn) {
  // A subsystem's problem with its consensus terms active, evaluated at four trajectories
  // from four threads at once (each with its own OcpData), gives what one thread gives.
  Case s("problems/quadruped_trot.toml", "splits/quadruped_front_back.toml");
  SolverRegistry registry;
  DistributedProblem d = makeDistributed(*s.built.ocp, s.split, registry);
  d.engine->setTrajectory(s.built.initial_guess);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(d.engine->iterate().status, ConsensusStatus::IterationTaken);
  OcpProblem& front = *d.problems.front();
  ASSERT_FALSE(front.nodeTerms().empty());  // the precondition: the node terms take part
  std::mt19937 rng(5);
  std::vector<OcpTrajectory> points(4, d.engine->localTrajectory(0));
  std::vector<OcpEvaluation> sequential(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    for (VecX& v : points[p].v) v += test::randomVector(rng, static_cast<int>(v.size()), 0.05);
    front.evaluate(points[p], sequential[p]);
  }
  std::vector<OcpEvaluation> parallel(points.size());
  std::vector<std::thread> threads;
  for (std::size_t p = 0; p < points.size(); ++p)
    threads.emplace_back([&, p] {
      OcpData data(front);
      for (int repeat = 0; repeat < 3; ++repeat) front.evaluate(points[p], parallel[p], data);
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t p = 0; p < points.size(); ++p)
    expectSameEvaluation(sequential[p], parallel[p], "point " + std::to_string(p));
  // Data made for another problem is refused, not misread.
  OcpData whole_data(*s.built.ocp);
  OcpEvaluation ignored;
  EXPECT_THROW(front.evaluate(points[0], ignored, whole_data), std::invalid_argument);
}

/// The sqp backend without a linearisation to reuse: resolveStep is the interface's
/// default, a new real-time step.
class StepOnlySolver : public SubsystemSolver {
 public:
  std::string name() const override { return "step-only"; }
  void setOptions(const SolverOptions& o) override { inner_.setOptions(o); }
  void setup(StageNlp& p) override { inner_.setup(p); }
  SolverStatus rtiStep(OcpTrajectory& w) override { return inner_.rtiStep(w); }
  SolverStatus solve(OcpTrajectory& w) override { return inner_.solve(w); }
  void resetWarmStart() override { inner_.resetWarmStart(); }
  void shiftWarmStart(int nodes) override { inner_.shiftWarmStart(nodes); }
  const SolverStatistics& statistics() const override { return inner_.statistics(); }

 private:
  sqp::SqpSolver inner_;
};

TEST(ConsensusEngine, InnerPassesWithoutAReusableLinearisationAreIterations) {
  // The engine's passes: with a backend that cannot reuse its linearisation, two passes in
  // one iteration are two iterations, bit for bit, and the record times both.
  Case s("problems/quadruped_trot.toml", "splits/quadruped_front_back.toml");
  const bool share = s.split.consensus.share_contact_forces;
  auto front = makeLocalProblem(*s.built.ocp, s.split.subsystems[0], share);
  auto hind = makeLocalProblem(*s.built.ocp, s.split.subsystems[1], share);
  auto run = [&](int inner, int iterations) {
    StepOnlySolver a, b;
    a.setup(*front);
    b.setup(*hind);
    ConsensusSettings settings = s.split.consensus;
    settings.inner_iterations = inner;
    settings.exchange_sensitivities = false;  // StepOnlySolver reports no multipliers
    ConsensusEngine engine(
        {ConsensusSubsystem{"front", front.get(), &a}, ConsensusSubsystem{"hind", hind.get(), &b}}, settings);
    engine.setTrajectory(s.built.initial_guess);
    ConsensusReport last;
    for (int it = 0; it < iterations; ++it) {
      last = engine.iterate();
      EXPECT_EQ(last.status, ConsensusStatus::IterationTaken);
    }
    return std::make_pair(engine.trajectory(), last.history.back());
  };
  const auto two_passes = run(2, 1);
  const auto two_iterations = run(1, 2);
  for (int k = 0; k <= s.built.ocp->horizon(); ++k) {
    ASSERT_EQ(two_passes.first.q[k], two_iterations.first.q[k]) << "node " << k;
    ASSERT_EQ(two_passes.first.v[k], two_iterations.first.v[k]) << "node " << k;
  }
  EXPECT_EQ(two_passes.second.residual, two_iterations.second.residual);
  const ConsensusIteration& rec = two_passes.second;
  EXPECT_EQ(rec.slowest_seconds, std::max(rec.subsystem_seconds[0], rec.subsystem_seconds[1]));
  EXPECT_GT(rec.wall_seconds, 0.0);
}

TEST(ConsensusEngine, BackendsCanBeMixed) {
  Case s("problems/quadruped_stand.toml", "splits/quadruped_front_back.toml");
  s.split.subsystems[1].backend = "ipopt";
  s.split.subsystems[1].options.clear();
  const OcpTrajectory central = s.centralSolution();
  SolverRegistry registry;
  DistributedProblem d = makeDistributed(*s.built.ocp, s.split, registry);
  EXPECT_EQ(d.solvers[0]->name(), "sqp");
  EXPECT_EQ(d.solvers[1]->name(), "ipopt");
  d.engine->setTrajectory(central);
  const ConsensusReport r = d.engine->solve();
  EXPECT_EQ(r.status, ConsensusStatus::Converged)
      << r.iterations << " iterations, residual " << r.history.back().residual;
  const TrajectoryDeviation dev = maxDeviation(*s.built.model, d.engine->trajectory(), central);
  EXPECT_LT(dev.base_position, 5e-3);
  EXPECT_LT(dev.joints, 0.02);
}

TEST(ConsensusEngine, AFailingSubsystemIsNamedAndTheLastGoodIterateKept) {
  for (auto fault : {FaultySolver::Fault::NaN, FaultySolver::Fault::Status, FaultySolver::Fault::Throw}) {
    Case s("problems/quadruped_stand.toml", "splits/quadruped_front_back.toml");
    auto front = makeLocalProblem(*s.built.ocp, s.split.subsystems[0]);
    auto hind = makeLocalProblem(*s.built.ocp, s.split.subsystems[1]);
    sqp::SqpSolver good;
    FaultySolver bad(fault, 2);
    good.setup(*front);
    bad.setup(*hind);
    ConsensusEngine engine(
        {ConsensusSubsystem{"front", front.get(), &good}, ConsensusSubsystem{"hind", hind.get(), &bad}});
    engine.setTrajectory(s.built.initial_guess);
    for (int it = 0; it < 2; ++it) ASSERT_EQ(engine.iterate().status, ConsensusStatus::IterationTaken);
    const OcpTrajectory before = engine.trajectory();
    const OcpTrajectory front_before = engine.localTrajectory(0);
    const int resets_before = bad.resets;
    const ConsensusReport r = engine.solve();  // must return, not hang or crash
    EXPECT_EQ(r.status, ConsensusStatus::SubsystemFailed);
    EXPECT_EQ(r.failed_subsystem, "hind");
    EXPECT_NE(r.failure.find("hind: "), std::string::npos) << r.failure;
    if (fault == FaultySolver::Fault::Throw) {
      EXPECT_NE(r.failure.find("out of memory"), std::string::npos);
    }
    if (fault == FaultySolver::Fault::Status) {
      EXPECT_NE(r.failure.find("linear solve failed"), std::string::npos);
    }
    // The failed solver's warm start (built on the bad step) is dropped; the good one keeps its.
    EXPECT_EQ(bad.resets, resets_before + 1);
    const TrajectoryDeviation kept = maxDeviation(*s.built.model, engine.trajectory(), before);
    EXPECT_EQ(kept.base_position, 0.0);
    EXPECT_EQ(kept.joints, 0.0);
    const TrajectoryDeviation rolled_back =
        maxDeviation(*s.built.model, engine.localTrajectory(0), front_before);
    EXPECT_EQ(rolled_back.base_position + rolled_back.joints, 0.0)
        << "the good subsystem's step is rolled back too";
    for (const auto& v : engine.trajectory().v) EXPECT_TRUE(v.allFinite());
  }
}

TEST(ConsensusEngine, AFailureInALaterInnerPassKeepsTheLastCompleteUpdate) {
  // Two updates per iteration; the hind solver fails in the second update of the second
  // iteration. What is kept is the iterate after the three good updates: the same as three
  // one-update iterations (the faulty backend cannot reuse its linearisation, so each
  // update is a step), with local iterates, consensus and duals from the same update.
  Case s("problems/quadruped_stand.toml", "splits/quadruped_front_back.toml");
  auto front = makeLocalProblem(*s.built.ocp, s.split.subsystems[0]);
  auto hind = makeLocalProblem(*s.built.ocp, s.split.subsystems[1]);
  auto engineWith = [&](SubsystemSolver& a, SubsystemSolver& b, int inner) {
    a.setup(*front);
    b.setup(*hind);
    ConsensusSettings settings;
    settings.inner_iterations = inner;
    auto e = std::make_unique<ConsensusEngine>(
        std::vector<ConsensusSubsystem>{{"front", front.get(), &a}, {"hind", hind.get(), &b}}, settings);
    e->setTrajectory(s.built.initial_guess);
    return e;
  };
  StepOnlySolver good_a, good_b;
  auto reference = engineWith(good_a, good_b, 1);
  for (int it = 0; it < 3; ++it) ASSERT_EQ(reference->iterate().status, ConsensusStatus::IterationTaken);

  StepOnlySolver good;
  FaultySolver bad(FaultySolver::Fault::Status, 3);
  auto engine = engineWith(good, bad, 2);
  ASSERT_EQ(engine->iterate().status, ConsensusStatus::IterationTaken);
  const ConsensusReport r = engine->iterate();
  EXPECT_EQ(r.status, ConsensusStatus::SubsystemFailed);
  EXPECT_EQ(r.failed_subsystem, "hind");
  for (int k = 0; k <= s.built.ocp->horizon(); ++k) {
    ASSERT_EQ(engine->trajectory().q[k], reference->trajectory().q[k]) << "node " << k;
    ASSERT_EQ(engine->trajectory().v[k], reference->trajectory().v[k]) << "node " << k;
    for (int i = 0; i < 2; ++i) {
      ASSERT_EQ(engine->localTrajectory(i).v[k], reference->localTrajectory(i).v[k]) << "node " << k;
      ASSERT_EQ(engine->duals()[i][k], reference->duals()[i][k]) << "node " << k;
    }
  }
}
