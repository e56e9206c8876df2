#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with ctest; then the
# same tests under AddressSanitizer + UndefinedBehaviorSanitizer and the consensus tests
# under ThreadSanitizer (scripts/test_sanitizers.sh), then each fuzz harness for a bounded
# time (scripts/test_fuzz.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
(cd build && ctest -j"$(nproc)" --output-on-failure --timeout 600)
bash scripts/test_sanitizers.sh
bash scripts/test_fuzz.sh
