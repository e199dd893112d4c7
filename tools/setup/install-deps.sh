#!/usr/bin/env bash
# Installs every Debian package ttdyn needs (docs/model.md §2). Idempotent and non-interactive:
# packages already present are skipped, so a second run is a no-op apart from the check.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev            # linear algebra, unsupported/Eigen/FFT (kissfft backend)
  libgtest-dev libgmock-dev # suites/unit, suites/analytic
  libboost-test-dev        # suites/verification (Boost.Test)
  libboost-iostreams-dev libboost-filesystem-dev  # gnuplot-iostream needs both
  libfccp-dev              # fast-cpp-csv-parser
  libgnuplot-iostream-dev gnuplot-nox  # report figures (pngcairo, svg)
  libtoml11-dev            # case and parameter files
  libcli11-dev             # the ttdyn command line
  libfmt-dev               # formatting
  libbenchmark-dev         # micro-benchmarks (never in the CI gate)
  libxml2-utils            # xmllint: the tests read the JUnit files back (suites/cli/check_junit.cmake)
  slurmctld slurmd slurm-client munge  # the cluster test: a single-node slurm (suites/cli/cluster/)
  chromium python3         # the report page test: the page opened headless, its links and images checked
)
# `--fuzz`: also what the fuzz preset needs (tools/fuzz-campaign.sh).
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES+=(clang libclang-rt-dev)  # clang++ with libFuzzer and the ASan/UBSan runtimes
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
