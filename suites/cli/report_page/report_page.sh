#!/usr/bin/env bash
# The report page as a reader first sees it (issue 14), in a real browser: a report on two cheap
# cases, one of them made to fail by a scaled channel in a scratch copy of its golden folder, is
# loaded in headless Chromium; check_report_page.py then asserts on the loaded document (summary
# first, the failing case at its top, collapsible check rows), on every image (a PNG, not of one
# colour), on every relative link, and on a screenshot of the page.
# Usage: report_page.sh TTDYN SOURCE_DIR WORK_DIR. Exit 0 when every check holds.
set -euo pipefail
exe=$1 src=$2 work=$3
failing=VTM-rigid-tangent-quick
passing=H0-quarter-car

fail() { echo "report page: $*" >&2; exit 1; }
# No browser is a failure, not a skip: CI installs it, and a skipped test would hide the page.
command -v chromium >/dev/null || fail "chromium not found: install it (tools/setup/install-deps.sh)"
command -v python3 >/dev/null || fail "python3 not found: install it (tools/setup/install-deps.sh)"

rm -rf "$work"
mkdir -p "$work/golden"
# A scratch golden root: every folder as it is (linked; the report's model figures and claims
# read the golden series of other cases), but the failing case's with car1.body.z scaled by 1.05
# (column 2 of series.csv), so its run differs from it by 5 % there and nowhere else.
for d in "$src"/golden/*/; do
  ln -s "${d%/}" "$work/golden/$(basename "$d")"
done
rm "$work/golden/$failing"
cp -r "$src/golden/$failing" "$work/golden/"
awk -F, -v OFS=, 'NR > 1 { $2 = sprintf("%.10e", $2 * 1.05) } { print }' \
  "$src/golden/$failing/series.csv" >"$work/golden/$failing/series.csv"

# The passing case is named first: the page must still list the failing one first.
set +e
"$exe" report --out "$work/out" --golden "$work/golden" --case "$passing" --case "$failing" \
  >"$work/report.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || { cat "$work/report.log" >&2; fail "ttdyn report exited $rc, expected 1 (a failed check)"; }
page="$work/out/index.html"
[ -f "$page" ] || fail "$page not written"

# A fresh profile inside the work folder: the browser writes nothing to $HOME, and two runs of
# the test never share state. --no-sandbox: the test may run as root (a CI container).
browser=(chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run
         --user-data-dir="$work/profile" --hide-scrollbars)
timeout 120 "${browser[@]}" --dump-dom "file://$page" >"$work/dom.html" 2>"$work/browser.log" ||
  { cat "$work/browser.log" >&2; fail "headless chromium could not load $page"; }
grep -q '<table class="summary">' "$work/dom.html" ||
  fail "the loaded page has no summary table ($work/dom.html)"
timeout 120 "${browser[@]}" --window-size=1280,900 --screenshot="$work/page.png" "file://$page" \
  >>"$work/browser.log" 2>&1 || { cat "$work/browser.log" >&2; fail "no screenshot of $page"; }
python3 "$(dirname "$0")/check_report_page.py" "$page" "$work/dom.html" "$work/page.png" \
  "$failing" "$passing"
