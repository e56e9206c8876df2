#!/usr/bin/env bash
# Fuzzing stage: libFuzzer (Debian's clang) on the URDF loader, the problem, split and
# scenario readers, and the SRDF and mesh readers of robot init, each for FUZZ_SECONDS (default 60) from seed corpora made of the files
# in configs/ and tests/data. A crash, a leak or a hang fails the stage; the input that
# did it is left in build-fuzz/findings/ (each found so far is a file in tests/data and
# a test). Run by test.sh after the sanitizer stage.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/install_packages.sh
install_packages clang libclang-rt-14-dev
seconds=${FUZZ_SECONDS:-60}

echo "==> fuzz stage: building the harnesses with clang (build-fuzz)"
mkdir -p build-fuzz
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DDWMPC_BUILD_FUZZERS=ON -DDWMPC_BUILD_TESTS=OFF \
  -DDWMPC_BUILD_BENCHMARKS=OFF > build-fuzz/setup.log 2>&1 || { cat build-fuzz/setup.log; exit 1; }
cmake --build build-fuzz -j"$(nproc)" --target fuzz_urdf fuzz_problem fuzz_split fuzz_scenario fuzz_srdf_mesh \
  >> build-fuzz/setup.log 2>&1 || { tail -50 build-fuzz/setup.log; exit 1; }

seed_corpus() {  # seed_corpus NAME FILES...: a fresh corpus directory of copies
  local dir=build-fuzz/corpus/$1
  shift
  rm -rf "$dir" && mkdir -p "$dir"
  cp "$@" "$dir"/
  echo "$dir"
}
mkdir -p build-fuzz/findings
failed=0
run() {  # run HARNESS CORPUS
  echo "==> fuzzing $1 for ${seconds} s"
  if ! (cd build-fuzz/findings && ASAN_OPTIONS=detect_leaks=1 ../fuzz/"$1" -max_total_time="$seconds" \
        -timeout=20 -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 "../../$2" 2>&1 | tail -25); then
    echo "==> $1: FAILED (the input is in build-fuzz/findings)"
    failed=1
  fi
}
run fuzz_urdf "$(seed_corpus urdf configs/robots/*.urdf tests/data/*.urdf tests/data/truncated_utf8.xml)"
run fuzz_problem "$(seed_corpus problem configs/problems/*.toml tests/data/*stand*.toml)"
run fuzz_split "$(seed_corpus split configs/splits/*.toml tests/data/*split*.toml)"
run fuzz_scenario "$(seed_corpus scenario configs/scenarios/*.toml tests/data/*scenario*.toml)"
run fuzz_srdf_mesh "$(seed_corpus srdf_mesh configs/robots/*.srdf tests/data/foot.* tests/data/truncated_utf8.xml)"
if ((failed)); then
  echo "fuzz: FAILED"
  exit 1
fi
echo "fuzz: 5 harnesses, ${seconds} s each, no crash, leak or hang"
