#!/usr/bin/env bash
# Speed sweeps (docs/model.md §12): `ttdyn sweep run` on the four-point quarter-car sweep.
# - The merged table is byte-identical for --jobs 1 and --jobs 2.
# - Run again, every point is reused and the table is unchanged; a point whose folder is
#   incomplete (no run.toml) is the only one rerun; other parameters (--set) rerun all.
# - SIGINT to the sweep while its second point runs: the sweep stops within two seconds with exit
#   130, the running point's folder says complete = false, no table is written; run again, the
#   finished point is reused and the others run.
# Usage: sweep.sh EXE SRC WORK
EXE=$1 SRC=$2 WORK=$3
. "$(dirname "$0")/common.sh"
CASE=suites/cli/sweep/quarter-car-sweep.toml
ID=quarter-car-sweep

sweep() {  # sweep LOG ARGS…: ttdyn sweep run CASE ARGS…, exit 0 expected
  local log=$1
  shift
  "$EXE" sweep run "$CASE" "$@" >"$log" 2>&1
  local rc=$?
  [ "$rc" -eq 0 ] || { cat "$log" >&2; fail "sweep run $*: exit $rc"; }
}

sweep "$WORK/one.log" --out "$WORK/one" --jobs 1
sweep "$WORK/two.log" --out "$WORK/two" --jobs 2
T1=$WORK/one/$ID/sweep.csv T2=$WORK/two/$ID/sweep.csv
cmp "$T1" "$T2" || fail "the tables of --jobs 1 and --jobs 2 differ"
# 4 points × the quarter car's 8 metrics, after 3 header lines
[ "$(wc -l <"$T1")" -eq $((3 + 4 * 8)) ] || { cat "$T1" >&2; fail "sweep.csv: not 4 × 8 rows"; }
expect_match "$T1" '^speed\[km/h\],cars,model,car,metric,unit,value$' "sweep.csv header"
expect_match "$T1" '^350,1,VTM,-,contact\.P\.max,N,[0-9.e+]+$' "sweep.csv row"
no_temporaries "$WORK"

sweep "$WORK/again.log" --out "$WORK/two" --jobs 2
expect_match "$WORK/again.log" '4 points \(4 reused\)' "a second run"
cmp "$T1" "$T2" || fail "the table changed when every point was reused"

rm "$WORK/two/$ID/v250/run.toml"
sweep "$WORK/one-missing.log" --out "$WORK/two" --jobs 2
expect_match "$WORK/one-missing.log" '4 cases, 3 reused, 1 to run' "an incomplete point"
expect_match "$WORK/one-missing.log" '\[4/4\] v250 done' "an incomplete point"
cmp "$T1" "$T2" || fail "the table changed when one point was rerun"

sweep "$WORK/other.log" --out "$WORK/two" --jobs 2 --set run.duration=9
expect_match "$WORK/other.log" '4 cases, 0 reused, 4 to run' "other parameters"

# Interruption: points of ≈ 1.7 s (10⁷ steps of 1e-4 s) in a release build.
OUT=$WORK/stopped LOG=$WORK/stopped.log
"$EXE" sweep run "$CASE" --out "$OUT" --jobs 1 --set run.duration=1000 output.rate_hz=20 \
  >"$LOG" 2>&1 &
pid=$!
for _ in $(seq 1 600); do  # until the first point is done (at most 60 s)
  grep -q '\[1/4\] v200 done' "$LOG" && break
  sleep 0.1
done
grep -q '\[1/4\] v200 done' "$LOG" || { kill "$pid"; cat "$LOG" >&2; fail "the first point never finished"; }
sleep 0.3  # the second point is in its time loop
t0=$(now_ms)
kill -s INT "$pid"
wait "$pid"
rc=$? ms=$(($(now_ms) - t0))
echo "sweep SIGINT: exit $rc after $ms ms"
[ "$rc" -eq 130 ] || { cat "$LOG" >&2; fail "sweep: exit $rc after SIGINT, expected 130"; }
[ "$ms" -le 2000 ] || fail "sweep: stopped $ms ms after SIGINT (limit 2000 ms)"
expect_match "$LOG" 'ttdyn: interrupted: ' "sweep: no interruption message"
expect_match "$OUT/$ID/v250/run.toml" '^complete = false$' "the interrupted point"
[ ! -e "$OUT/$ID/v300" ] || fail "a point after the interrupted one was started"
[ ! -e "$OUT/$ID/sweep.csv" ] || fail "an interrupted sweep wrote its table"
no_temporaries "$WORK"
sweep "$WORK/resumed.log" --out "$OUT" --jobs 2 --set run.duration=1000 output.rate_hz=20
expect_match "$WORK/resumed.log" '4 cases, 1 reused, 3 to run' "the resumed sweep"
[ -e "$OUT/$ID/sweep.csv" ] || fail "the resumed sweep wrote no table"
echo "sweep: ok"
