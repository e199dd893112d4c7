#!/usr/bin/env bash
# An unwritable output folder (issue 18): exit 2 with a message naming the path, nothing written.
#   under-file: the output folder lies under a regular file (fails for root too);
#   read-only:  the output folder's parent is chmod 0555 (skipped as root, whom chmod does not stop:
#               exit 77, CTest's SKIP_RETURN_CODE).
# Usage: unwritable.sh EXE SRC WORK under-file|read-only
EXE=$1 SRC=$2 WORK=$3 KIND=$4
. "$(dirname "$0")/common.sh"
CASE=suites/cases/H0-quarter-car.toml
case "$KIND" in
  under-file)
    : >"$WORK/plain"
    PARENT=$WORK/plain
    ;;
  read-only)
    if [ "$(id -u)" -eq 0 ]; then
      echo "SKIP: running as root, where chmod 0555 does not stop writes (under-file covers root)"
      exit 77
    fi
    mkdir -p "$WORK/ro" && chmod 0555 "$WORK/ro"
    trap 'chmod 0755 "$WORK/ro"' EXIT
    PARENT=$WORK/ro
    ;;
  *) fail "unknown kind $KIND" ;;
esac

"$EXE" run "$CASE" --out "$PARENT/run" >"$WORK/run.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { cat "$WORK/run.log" >&2; fail "run: exit $rc, expected 2"; }
expect_match "$WORK/run.log" "ttdyn: error: cannot .*$PARENT/run" "run"

"$EXE" golden update "$CASE" --golden "$PARENT/golden" >"$WORK/golden.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { cat "$WORK/golden.log" >&2; fail "golden update: exit $rc, expected 2"; }
expect_match "$WORK/golden.log" "ttdyn: error: cannot .*$PARENT/golden" "golden update"

no_temporaries "$WORK"
[ ! -e "$PARENT/run" ] && [ ! -e "$PARENT/golden" ] || fail "something was written under $PARENT"
echo "PASS"
