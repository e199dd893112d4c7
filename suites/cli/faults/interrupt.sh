#!/usr/bin/env bash
# SIGINT during `ttdyn run` and `ttdyn check`, SIGTERM during `ttdyn golden update` (issue 18):
# each stops within a second of the signal with exit 128 + signal, leaves no temporary file, and
# - run: run.toml says complete = false with the signal and the time; series.csv keeps the rows
#   recorded up to the signal, whole rows only. A second SIGINT lands during the cleanup and
#   changes nothing.
# - golden update (into a copy of the golden folder): the old folder is byte-identical afterwards.
# Usage: interrupt.sh EXE SRC WORK
EXE=$1 SRC=$2 WORK=$3
. "$(dirname "$0")/common.sh"
CASE=suites/cases/VTM-rigid-tangent-quick.toml  # rigid track: set-up ≪ 1 s, ≈ 10⁴ steps/s
# Well inside the time loop: 1 s after the time the case's set-up takes (`ttdyn validate` builds the
# model, solves its static state and computes the time-step limit, as a run does before its loop),
# at least 1.5 s — a sanitizer build's set-up takes several times the release build's.
t_start=$(now_ms)
"$EXE" validate "$CASE" >/dev/null 2>&1 || fail "calibration (ttdyn validate) failed"
CALIBRATION_MS=$(($(now_ms) - t_start))
signal_after() {  # signal_after FACTOR: FACTOR × the calibration + 1 s, at least 1.5 s
  awk -v ms="$CALIBRATION_MS" -v f="$1" 'BEGIN { s = f * ms / 1000 + 1; print (s < 1.5 ? 1.5 : s) }'
}
# The run (800 m) is long: twice the calibration. golden update and check run the case as written
# (160 m), which a sanitizer build finishes in a few seconds: once the calibration.
SIGNAL_AFTER_S=$(signal_after 1)
MAX_STOP_MS=1000                                 # the promise: stopped within a second

# interrupt SIGNAL EXPECTED_EXIT LOG COMMAND…: starts COMMAND, sends SIGNAL after SIGNAL_AFTER_S
# and a second SIGINT 20 ms later; checks the exit code and the latency, prints the latency.
interrupt() {
  local sig=$1 expected=$2 log=$3
  shift 3
  "$EXE" "$@" >"$log" 2>&1 &
  local pid=$!
  sleep "$SIGNAL_AFTER_S"
  kill -0 "$pid" 2>/dev/null || { cat "$log" >&2; fail "$* ended before the signal"; }
  local t0
  t0=$(now_ms)
  kill -s "$sig" "$pid"
  sleep 0.02
  kill -s INT "$pid" 2>/dev/null  # the second signal, during the cleanup
  wait "$pid"
  local rc=$? t1
  t1=$(now_ms)
  local ms=$((t1 - t0))
  echo "$1 $sig: exit $rc after $ms ms"
  [ "$rc" -eq "$expected" ] || { cat "$log" >&2; fail "$*: exit $rc, expected $expected"; }
  # Stopped by ttdyn itself (not by the signal's default action, which the shell reports alike).
  expect_match "$log" "ttdyn: interrupted: " "$1: no interruption message"
  [ "$ms" -le "$MAX_STOP_MS" ] || fail "$1: stopped $ms ms after $sig (limit $MAX_STOP_MS ms)"
}

# run: SIGINT (exit 130)
OUT=$WORK/run
SIGNAL_AFTER_S=$(signal_after 2)
interrupt INT 130 "$WORK/run.log" run "$CASE" --out "$OUT" --set run.distance=800
SIGNAL_AFTER_S=$(signal_after 1)
no_temporaries "$WORK"
expect_match "$OUT/run.toml" '^complete = false$' "run.toml"
expect_match "$OUT/run.toml" '^stopped = "SIGINT at t = [0-9.e+-]+ s' "run.toml"
# The vehicle runner hands over the rows recorded up to the signal: whole rows only, at least one.
[ -e "$OUT/series.csv" ] || fail "run: no series.csv kept after SIGINT"
csv_rows_complete "$OUT/series.csv"
rows=$(($(wc -l <"$OUT/series.csv") - 1))
[ "$rows" -ge 1 ] || fail "run: series.csv has no rows"
echo "series.csv: $rows whole rows"

# golden update: SIGTERM (exit 143), into a copy of the golden folder
GOLDEN=$WORK/golden
mkdir -p "$GOLDEN" && cp -r golden/VTM-rigid-tangent-quick "$GOLDEN/" || fail "cannot copy golden"
cp -r "$GOLDEN" "$WORK/golden-before"
interrupt TERM 143 "$WORK/golden.log" golden update "$CASE" --golden "$GOLDEN"
no_temporaries "$WORK"
diff -r "$WORK/golden-before" "$GOLDEN" >&2 || fail "golden update changed the golden folder"

# check: SIGINT (exit 130), against the same copy
interrupt INT 130 "$WORK/check.log" check "$CASE" --golden "$GOLDEN" --out "$WORK/check"
no_temporaries "$WORK"
diff -r "$WORK/golden-before" "$GOLDEN" >&2 || fail "check changed the golden folder"
echo "PASS"
