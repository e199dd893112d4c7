#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds (release), and runs the
# CI tiers unit + analytic + quick + cluster with CTest. Usage: bash tools/run-tests.sh [extra ctest args]
# CTest's JUnit XML (one <testcase> per test, verification.<case> per golden case) lands in
# reports/out/junit/ctest.xml for a CI server (GitLab artifacts:reports:junit, Jenkins junit).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
junit="$(pwd)/reports/out/junit/ctest.xml"
mkdir -p "$(dirname "$junit")"
ctest --preset release --output-junit "$junit" "$@"
