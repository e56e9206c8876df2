// The consensus engine over a transport: what a process sends is what the others read, and
// processes that each solve part of the split reach the iterates of one process that solves
// all of it, to the last bit. The processes are threads here, each with its own problems and
// solvers, joined by an in-memory transport; tests/mpi_closed_loop.py runs the MPI one.
#include <gtest/gtest.h>

#include <condition_variable>
#include <dwmpc/subsystems/consensus_transport.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <mutex>
#include <thread>
#include <vector>

#include "consensus_test_case.hpp"

namespace dwmpc {
namespace {

using consensus_test::Case;

TEST(PackedMessage, ReadsBackWhatWasWritten) {
  PackedMessage m;
  VecX x(3);
  x << 1.5, -2.0, 1e-300;
  m.put(42.0);
  m.put(x);
  for (const std::string& text : {std::string(), std::string("front"), std::string("8 chars!"),
                                  std::string("nine char"), std::string("a\0b", 3)})
    m.put(text);
  m.rewind();
  EXPECT_EQ(m.takeDouble(), 42.0);
  VecX y(3);
  m.take(y);
  EXPECT_EQ(y, x);
  EXPECT_EQ(m.takeString(), "");
  EXPECT_EQ(m.takeString(), "front");
  EXPECT_EQ(m.takeString(), "8 chars!");
  EXPECT_EQ(m.takeString(), "nine char");
  EXPECT_EQ(m.takeString(), std::string("a\0b", 3));
  EXPECT_THROW(m.takeDouble(), std::runtime_error);  // nothing left
}

TEST(PackedMessage, RefusesAShortMessage) {
  PackedMessage m;
  m.put(1.0);
  m.rewind();
  VecX y(2);
  try {
    m.take(y);
    FAIL() << "a vector longer than the message was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ended after 1 numbers"), std::string::npos) << e.what();
  }
}

/// Processes as threads: a barrier and one slot per subsystem plus one for the root.
class Hub {
 public:
  Hub(int processes, int subsystems) : processes_(processes), slots_(subsystems) {}
  void barrier() {
    std::unique_lock<std::mutex> lock(mutex_);
    const long generation = generation_;
    if (++waiting_ == processes_) {
      waiting_ = 0;
      ++generation_;
      cv_.notify_all();
    } else {
      cv_.wait(lock, [&] { return generation_ != generation; });
    }
  }
  std::vector<PackedMessage>& slots() { return slots_; }
  PackedMessage& root() { return root_; }

 private:
  int processes_;
  std::vector<PackedMessage> slots_;
  PackedMessage root_;
  std::mutex mutex_;
  std::condition_variable cv_;
  int waiting_ = 0;
  long generation_ = 0;
};

/// Subsystem i on process i mod processes, as the MPI transport places them.
class InMemoryTransport : public ConsensusTransport {
 public:
  InMemoryTransport(Hub& hub, int rank, int processes) : hub_(hub), rank_(rank), processes_(processes) {}
  std::string describe() const override { return "in memory"; }
  bool solvesHere(int i) const override { return i % processes_ == rank_; }
  bool isRoot() const override { return rank_ == 0; }
  void shareFromOwners(std::vector<PackedMessage>& messages) override {
    for (std::size_t i = 0; i < messages.size(); ++i)
      if (solvesHere(static_cast<int>(i))) hub_.slots()[i] = messages[i];
    hub_.barrier();
    for (std::size_t i = 0; i < messages.size(); ++i)
      if (!solvesHere(static_cast<int>(i))) messages[i] = hub_.slots()[i];
    hub_.barrier();  // nobody writes the slots before everybody has read them
  }
  void broadcastFromRoot(PackedMessage& message) override {
    if (isRoot()) hub_.root() = message;
    hub_.barrier();
    if (!isRoot()) message = hub_.root();
    hub_.barrier();
  }

 private:
  Hub& hub_;
  int rank_, processes_;
};

/// What one process's engine ends with after start-up iterations and receding-horizon ticks.
struct Outcome {
  OcpTrajectory consensus;
  std::vector<OcpTrajectory> local;
  std::vector<double> residual;
  std::vector<std::vector<VecX>> sensitivities;
};

/// Runs the split in one process (hub null) or as process `rank` of `processes`.
Outcome run(const std::string& problem, const std::string& split, Hub* hub, int rank, int processes) {
  Case s(problem, split);
  SolverRegistry registry;
  DistributedProblem d = makeDistributed(*s.built.ocp, s.split, registry);
  if (hub) d.engine->setTransport(std::make_shared<InMemoryTransport>(*hub, rank, processes));
  // Every process but the root starts from a guess it does not get to use: the root's wins.
  OcpTrajectory guess = s.built.initial_guess;
  if (rank != 0)
    for (VecX& q : guess.q) q *= 2.0;
  d.engine->setTrajectory(guess);
  Outcome out;
  for (int it = 0; it < 6; ++it) {
    if (it >= 3) d.engine->shift();  // receding-horizon ticks after three start-up iterations
    const ConsensusReport r = d.engine->iterate();
    EXPECT_EQ(r.status, ConsensusStatus::IterationTaken) << r.failure;
    out.residual.push_back(r.history.front().residual);
  }
  out.consensus = d.engine->trajectory();
  for (std::size_t i = 0; i < d.problems.size(); ++i)
    out.local.push_back(d.engine->localTrajectory(static_cast<int>(i)));
  out.sensitivities = d.engine->sensitivities();
  return out;
}

void expectSame(const OcpTrajectory& a, const OcpTrajectory& b, const std::string& what) {
  for (const auto& [x, y] : {std::pair{&a.q, &b.q}, {&a.v, &b.v}, {&a.tau, &b.tau}, {&a.lambda, &b.lambda}}) {
    ASSERT_EQ(x->size(), y->size()) << what;
    for (std::size_t k = 0; k < x->size(); ++k) ASSERT_EQ((*x)[k], (*y)[k]) << what << ", node " << k;
  }
}

void expectProcessesAgreeWithOne(const std::string& problem, const std::string& split, int processes) {
  const Outcome one = run(problem, split, nullptr, 0, 1);
  Hub hub(processes, static_cast<int>(one.local.size()));
  std::vector<Outcome> outcomes(static_cast<std::size_t>(processes));
  std::vector<std::thread> threads;
  for (int r = 0; r < processes; ++r)
    threads.emplace_back(
        [&, r] { outcomes[static_cast<std::size_t>(r)] = run(problem, split, &hub, r, processes); });
  for (auto& t : threads) t.join();
  ASSERT_GT(one.residual.front(), 0.0);  // the subsystems had something to agree on
  for (int r = 0; r < processes; ++r) {
    const Outcome& o = outcomes[static_cast<std::size_t>(r)];
    const std::string who = "process " + std::to_string(r);
    EXPECT_EQ(o.residual, one.residual) << who;
    expectSame(o.consensus, one.consensus, who + ": consensus");
    for (std::size_t i = 0; i < one.local.size(); ++i)
      expectSame(o.local[i], one.local[i], who + ": subsystem " + std::to_string(i));
    ASSERT_EQ(o.sensitivities.size(), one.sensitivities.size());
    for (std::size_t i = 0; i < one.sensitivities.size(); ++i) {
      ASSERT_EQ(o.sensitivities[i].size(), one.sensitivities[i].size()) << who;
      for (std::size_t k = 0; k < one.sensitivities[i].size(); ++k)
        ASSERT_EQ(o.sensitivities[i][k], one.sensitivities[i][k])
            << who << ": prices of " << i << ", node " << k;
    }
  }
}

TEST(ConsensusTransport, TwoProcessesGiveTheIteratesOfOne) {
  // Front/back with exchanged sensitivities (the split's setting): prices cross processes too.
  expectProcessesAgreeWithOne("problems/quadruped_trot.toml", "splits/quadruped_front_back.toml", 2);
}

TEST(ConsensusTransport, TwoProcessesForThreeSubsystems) {
  // The arm split over two processes: one of them solves two subsystems.
  expectProcessesAgreeWithOne("problems/quadruped_arm_trot.toml", "splits/quadruped_arm_three.toml", 2);
}

}  // namespace
}  // namespace dwmpc
