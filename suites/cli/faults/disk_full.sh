#!/usr/bin/env bash
# A full disk, without root: `ulimit -f` (RLIMIT_FSIZE) makes every write beyond the limit fail
# with EFBIG (ttdyn ignores SIGXFSZ, which would otherwise kill it). `ttdyn run` and `ttdyn golden
# update` must exit 2 with a message naming the file, leave no partial or temporary file, and
# leave the old golden folder byte-identical (issue 18).
# Usage: disk_full.sh EXE SRC WORK
EXE=$1 SRC=$2 WORK=$3
. "$(dirname "$0")/common.sh"
CASE=suites/cases/H0-quarter-car.toml  # series.csv ≈ 490 kB, run.toml < 1 kB
LIMIT_KB=64                             # below series.csv, above every other file

OUT=$WORK/run
(ulimit -f "$LIMIT_KB" && exec "$EXE" run "$CASE" --out "$OUT") >"$WORK/run.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { cat "$WORK/run.log" >&2; fail "run: exit $rc, expected 2"; }
expect_match "$WORK/run.log" "cannot write $OUT/series.csv: File too large" "run"
no_temporaries "$WORK"
left=$(find "$OUT" -type f)
[ -z "$left" ] || fail "run: partial outputs left: $left"

GOLDEN=$WORK/golden
mkdir -p "$GOLDEN" && cp -r golden/H0-quarter-car "$GOLDEN/" || fail "cannot copy golden"
cp -r "$GOLDEN" "$WORK/golden-before"
(ulimit -f "$LIMIT_KB" && exec "$EXE" golden update "$CASE" --golden "$GOLDEN") \
  >"$WORK/golden.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { cat "$WORK/golden.log" >&2; fail "golden update: exit $rc, expected 2"; }
expect_match "$WORK/golden.log" "cannot write $GOLDEN/H0-quarter-car.tmp[0-9]+/series.csv: File too large" \
  "golden update"
no_temporaries "$WORK"
diff -r "$WORK/golden-before" "$GOLDEN" >&2 || fail "golden update changed the golden folder"
echo "PASS"
