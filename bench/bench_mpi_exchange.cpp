// What the MPI transport costs per exchange on this machine, processes on one host. Run
// under mpirun; rank 0 reports, every rank runs the same fixed iteration counts (the
// exchanges are collective):
//   mpirun --oversubscribe -np 3 build/bench/bench_mpi_exchange --benchmark_repetitions=10
//     --benchmark_report_aggregates_only=true
//   - BM_ShareOneNumber:  shareFromOwners with one double per process (the latency floor of
//                         an exchange: every process sends to and waits for every other);
//   - BM_ShareIterates:   one ADMM pass's exchange (MpiTransport::shareFromOwners) with the
//                         messages the engine sends for the quadruped-with-arm MPC problem:
//                         each subsystem's whole local iterate and its solve record, every
//                         process receiving the others';
//   - BM_BroadcastState:  the closed loop's measurement (time, q, v) from rank 0 to all.
// Processes busy-polling for messages while others compute would slow those on a machine
// with fewer cores than processes; the transport yields between polls, which these figures
// include.
#include <benchmark/benchmark.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/mpi/mpi_transport.hpp>
#include <memory>

namespace {

using namespace dwmpc;

MpiSession* session = nullptr;
constexpr int kIterations = 2000;

/// A subsystem's message as the engine packs it: record, then the whole local iterate.
PackedMessage iterateMessage(const OcpTrajectory& w) {
  PackedMessage m;
  for (int k = 0; k < 4; ++k) m.put(0.0);  // status and times
  m.put(std::string());
  for (const auto* set : {&w.q, &w.v, &w.tau, &w.lambda, &w.a}) {
    m.put(static_cast<double>(set->size()));
    for (const VecX& x : *set) m.put(x);
  }
  return m;
}

const OcpTrajectory& armTrotGuess() {
  static const BuiltProblem built = buildProblem(
      loadProblemConfig(std::string(DWMPC_CONFIG_DIR) + "/problems/quadruped_arm_trot_mpc.toml"));
  static OcpTrajectory w = [] {
    OcpTrajectory g = built.initial_guess;
    g.a.assign(g.tau.size(), VecX::Zero(built.model->nv));
    return g;
  }();
  return w;
}

void BM_ShareOneNumber(benchmark::State& state) {
  if (session->size() < 2) {
    state.SkipWithError("needs two MPI processes");
    return;
  }
  MpiTransport two(*session, std::vector<std::string>(static_cast<std::size_t>(session->size()), "s"));
  std::vector<PackedMessage> messages(static_cast<std::size_t>(session->size()));
  for (auto& m : messages) m.put(1.0);
  for (auto _ : state) two.shareFromOwners(messages);  // every process one double to every other
  state.counters["processes"] = session->size();
}
BENCHMARK(BM_ShareOneNumber)->Iterations(kIterations)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ShareIterates(benchmark::State& state) {
  const std::vector<std::string> names = {"front", "hind", "arm"};
  if (session->size() > static_cast<int>(names.size())) {
    state.SkipWithError("at most three MPI processes (one per subsystem)");
    return;
  }
  MpiTransport transport(*session, names);
  std::vector<PackedMessage> messages(names.size(), iterateMessage(armTrotGuess()));
  for (auto _ : state) transport.shareFromOwners(messages);
  state.counters["bytes_per_subsystem"] = 8.0 * static_cast<double>(messages.front().data().size());
  state.counters["processes"] = session->size();
}
BENCHMARK(BM_ShareIterates)->Iterations(kIterations)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_BroadcastState(benchmark::State& state) {
  MpiTransport transport(*session, {"front", "hind", "arm"});
  const OcpTrajectory& w = armTrotGuess();
  PackedMessage m;
  m.put(1.0);
  m.put(0.5);
  m.put(w.q.front());
  m.put(w.v.front());
  const std::vector<double> sent = m.data();
  for (auto _ : state) {
    if (!transport.isRoot()) m.data() = sent;  // sized as the root's, as the relay's is
    transport.broadcastFromRoot(m);
  }
  state.counters["bytes"] = 8.0 * static_cast<double>(sent.size());
}
BENCHMARK(BM_BroadcastState)->Iterations(kIterations)->Unit(benchmark::kMicrosecond)->UseRealTime();

/// Prints nothing: the ranks but 0 run the benchmarks for their part of each exchange.
class SilentReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>&) override {}
};

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi;
  session = &mpi;
  benchmark::Initialize(&argc, argv);
  if (mpi.rank() == 0) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    SilentReporter silent;
    benchmark::RunSpecifiedBenchmarks(&silent);
  }
  benchmark::Shutdown();
  return 0;
}
