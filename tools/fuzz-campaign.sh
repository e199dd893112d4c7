#!/usr/bin/env bash
# A libFuzzer campaign on every reader (issue 18): builds the fuzz preset (clang, ASan + UBSan) and
# runs each fuzz_<target> for SECONDS (default 600) on its corpus, one target after the other.
# New interesting inputs go to build/fuzz/corpus/<target>/ (not the repository); a crash leaves
# crash-* in build/fuzz/artifacts/ — copy it into suites/fuzz/corpus/<target>/ with the fix so the
# replay test (fuzz.replay.<target>) guards it.
# Usage: bash tools/fuzz-campaign.sh [SECONDS] [TARGET…]   (targets: case_file profile
#        irregularity_csv golden_folder)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case_file profile irregularity_csv golden_folder)
bash tools/setup/install-deps.sh --fuzz
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
root="$PWD"
declare -A seeds=(
  [case_file]="suites/fuzz/corpus/case_file suites/cases/H0-quarter-car.toml suites/cli/bad-cases suites/cli/hostile-cases"
  [profile]="suites/fuzz/corpus/profile reference/data/profiles"
  [irregularity_csv]="suites/fuzz/corpus/irregularity_csv"
  [golden_folder]="suites/fuzz/corpus/golden_folder"
)
mkdir -p build/fuzz/artifacts
for t in "${targets[@]}"; do
  work="build/fuzz/corpus/$t"
  mkdir -p "$work"
  # Seed files that are single files are copied in (libFuzzer takes corpus folders).
  for s in ${seeds[$t]}; do
    if [ -d "$s" ]; then cp -n "$s"/* "$work"/ 2>/dev/null || true; else cp -n "$s" "$work"/; fi
  done
  echo "== fuzz_$t for ${seconds} s"
  # A crash stops this target's run (libFuzzer's rule) but not the campaign: the next target runs.
  "build/fuzz/suites/fuzz/fuzz_$t" "$work" \
    -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$root/build/fuzz/artifacts/$t-" > "build/fuzz/$t.log" 2>&1 || status=1
  grep -E "^#|Done|stat::|ERROR|crash" "build/fuzz/$t.log" | tail -12
done
crashes=$(find build/fuzz/artifacts -name '*-crash-*' -o -name '*-leak-*' -o -name '*-timeout-*' -o -name '*-oom-*' | wc -l)
echo "== artifacts in build/fuzz/artifacts: $crashes"
exit "${status:-0}"
