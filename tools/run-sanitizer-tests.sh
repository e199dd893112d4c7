#!/usr/bin/env bash
# The unit and analytic tiers under AddressSanitizer + UndefinedBehaviorSanitizer (preset asan: -O1,
# line tables, asserts on), as CI runs them after tools/run-tests.sh. Usage:
# bash tools/run-sanitizer-tests.sh [extra ctest args]. About 8–9 min to build from scratch on two
# cores and as long again for the tests; CTest's JUnit goes to reports/out/junit/ctest-asan.xml.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup/install-deps.sh
cmake --preset asan >/dev/null
cmake --build --preset asan
junit="$(pwd)/reports/out/junit/ctest-asan.xml"
mkdir -p "$(dirname "$junit")"
# halt_on_error: the first report fails the test; detect_leaks: the tests own every allocation.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --preset asan --output-junit "$junit" "$@"
