// A backend is unloaded safely whatever the machine's BLAS and load. The sqp plugin's
// CHOLMOD brings libgomp into a process that has no other copy (Debian's default, the
// pthread OpenBLAS); its OpenMP worker threads outlive the solve, and were the plugin's
// libraries unmapped when the registry drops it, those threads would fault.
//
// This executable links dwmpc_core alone (no backend, no BLAS), so that libgomp can only
// arrive with the plugin; the test checks that it did and that the team started, so it
// cannot pass on a machine where the bug would not show.
#include <gtest/gtest.h>
#include <link.h>

#include <chrono>
#include <cstring>
#include <dwmpc/solver/solver_registry.hpp>
#include <filesystem>
#include <set>
#include <thread>

#include "test_helpers.hpp"

using namespace dwmpc;

// OpenMP's dynamic mode sizes its team from the load average. This executable exports its
// own getloadavg (ENABLE_EXPORTS), which libgomp's call binds to: the machine looks idle
// and the team starts, whatever else runs beside the test.
extern "C" int getloadavg(double loadavg[], int nelem) {
  for (int i = 0; i < nelem; ++i) loadavg[i] = 0.0;
  return nelem;
}

namespace {

bool libraryMapped(const char* stem) {
  struct Search {
    const char* stem;
    bool found;
  } search{stem, false};
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name && std::strstr(info->dlpi_name, s->stem)) s->found = true;
        return 0;
      },
      &search);
  return search.found;
}

std::set<std::string> threadIds() {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task"))
    out.insert(e.path().filename().string());
  return out;
}

SolverStatus solveStand(SolverHandle& solver) {
  test::Stand s;
  solver->setup(*s.ocp);
  OcpTrajectory w = s.ocp->constantTrajectory(s.q, VecX::Zero(s.model.nv));
  return solver->solve(w);
}

}  // namespace

TEST(PluginUnload, OpenMpThreadsOutliveADroppedSqpPlugin) {
  ASSERT_FALSE(libraryMapped("libgomp"))
      << "precondition: libgomp is already in the process before any plugin (an OpenMP BLAS?); "
         "the test needs it to come with the plugin, as on a fresh Debian 12 (pthread OpenBLAS)";
  ASSERT_GE(std::thread::hardware_concurrency(), 2u) << "precondition: one CPU starts no OpenMP team";
  std::size_t team_threads = 0;
  {
    SolverRegistry registry;
    SolverHandle solver = registry.create("sqp");
    ASSERT_TRUE(libraryMapped("libgomp")) << "precondition: the sqp plugin's CHOLMOD brings no libgomp";
    const auto before = threadIds();
    EXPECT_EQ(solveStand(solver), SolverStatus::Converged);
    for (const auto& id : threadIds()) team_threads += before.count(id) ? 0 : 1;
  }  // the solver and the registry are dropped here: the plugin is dlclosed
  ASSERT_GT(team_threads, 0u) << "precondition: CHOLMOD's OpenMP team did not start";
  EXPECT_TRUE(libraryMapped("libgomp"))
      << "libgomp was unmapped while its " << team_threads << " worker thread(s) live";
  // The workers spin, then sleep in libgomp's code: unmapped, they fault within this time.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  // Loaded again after the drop, the plugin solves again (its team is reused).
  SolverRegistry registry;
  SolverHandle solver = registry.create("sqp");
  EXPECT_EQ(solveStand(solver), SolverStatus::Converged);
}
