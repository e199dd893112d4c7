# Shared by the fault tests (issue 18, runs that survive faults): sourced with EXE (the ttdyn
# binary), SRC (the source tree) and WORK (a scratch folder, emptied here) set.
set -u
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" || fail "cannot prepare $WORK"
cd "$SRC" || fail "no source tree $SRC"

# no_temporaries DIR…: no *.tmp<pid> file or folder left behind (atomic writes clean up).
no_temporaries() {
  local left
  left=$(find "$@" -name '*.tmp*' 2>/dev/null)
  [ -z "$left" ] || fail "temporary files left: $left"
}

# now_ms: wall clock in milliseconds.
now_ms() { echo $(( $(date +%s%N) / 1000000 )); }

# expect_match FILE REGEX WHAT: FILE's text matches the extended regex.
expect_match() {
  grep -Eq -- "$2" "$1" || { cat "$1" >&2; fail "$3: /$2/ not in $1"; }
}

# csv_rows_complete FILE: every row has the header's number of fields and the file ends with a
# newline, i.e. no row was cut short.
csv_rows_complete() {
  [ -s "$1" ] || fail "$1 is empty"
  [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1: last row cut short"
  awk -F, 'NR == 1 { n = NF } NF != n { bad = NR } END { exit bad ? 1 : 0 }' "$1" \
    || fail "$1: a row has not the header's number of fields"
}
