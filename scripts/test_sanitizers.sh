#!/usr/bin/env bash
# The test suite instrumented: AddressSanitizer with leak checking and
# UndefinedBehaviorSanitizer (no recovery: undefined behaviour fails its test) over every
# test, then ThreadSanitizer over the consensus engine's tests and the threaded evaluation. Run by test.sh after the
# plain suite; builds in build-asan and build-tsan.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs=$(nproc)

# Not run instrumented, by name:
#  - NoAllocation: it interposes malloc, which the sanitizers' runtimes own (not built
#    instrumented: tests/CMakeLists.txt).
#  - install.consumer_and_out_of_tree_plugin: it builds an uninstrumented consumer against
#    the instrumented install (the sanitizer runtime would not come first); the plain
#    stage runs it.
#  - cli.sim_biped_walks*: the 7 s stand-up-and-walk runs take too long instrumented for
#    CI's budget; cli.sim_stand_up runs the same code (stand-up scenario, both MPCs' paths).
#  - cli.suite_shards: seven suites and studies, past 15 minutes instrumented on two busy
#    cores; its parts run instrumented in mpi.closed_loop_* (the MPI transport) and
#    SuiteRecords.* (the shard files).
asan_skip='install\.consumer|cli\.sim_biped_walks|cli\.suite_shards'

echo "==> sanitizer stage: AddressSanitizer + UndefinedBehaviorSanitizer (build-asan)"
mkdir -p build-asan
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DDWMPC_SANITIZE=address,undefined -DDWMPC_BUILD_BENCHMARKS=OFF > build-asan/setup.log 2>&1 \
  || { cat build-asan/setup.log; exit 1; }
cmake --build build-asan -j"$jobs" >> build-asan/setup.log 2>&1 || { tail -50 build-asan/setup.log; exit 1; }
# The stage proves nothing unless the code is instrumented: check that it is. (ldd's list
# is read whole first: grep -q stops reading at its match, and under pipefail the SIGPIPE
# that ldd may then get would fail the check.)
asan_libs=$(ldd build-asan/apps/dwmpc)
grep -q libasan <<<"$asan_libs" && grep -q libubsan <<<"$asan_libs" \
  || { echo "build-asan/apps/dwmpc is not linked with libasan and libubsan"; exit 1; }
(
  cd build-asan
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest -j"$jobs" --output-on-failure --timeout 1200 -E "$asan_skip"
)

echo "==> sanitizer stage: ThreadSanitizer over the consensus engine, its transport and the threaded evaluation (build-tsan)"
mkdir -p build-tsan
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DDWMPC_SANITIZE=thread -DDWMPC_BUILD_BENCHMARKS=OFF > build-tsan/setup.log 2>&1 \
  || { cat build-tsan/setup.log; exit 1; }
cmake --build build-tsan -j"$jobs" --target test_consensus test_consensus_transport dwmpc_backend_sqp dwmpc_backend_ipopt dwmpc_backend_nlopt \
  >> build-tsan/setup.log 2>&1 || { tail -50 build-tsan/setup.log; exit 1; }
tsan_libs=$(ldd build-tsan/tests/test_consensus)
grep -q libtsan <<<"$tsan_libs" || { echo "build-tsan/tests/test_consensus is not linked with libtsan"; exit 1; }
(
  cd build-tsan
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  ctest -j"$jobs" --output-on-failure --timeout 1200 -R '^(ConsensusEngine|ConsensusTransport|WorkerPool|OcpData)\.'
)
