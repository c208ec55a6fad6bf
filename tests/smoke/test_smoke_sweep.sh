#!/usr/bin/env bash
# The CI smoke sweep through `limbmpc run`: every one of its four trials must
# succeed (a sweep whose trials all fail still writes every file, so the
# files alone prove nothing).
#   test_smoke_sweep.sh LIMBMPC CONFIG OUT [extra limbmpc run arguments...]
set -euo pipefail
limbmpc=$1 config=$2 out=$3
shift 3
rm -rf "$out"
"$limbmpc" run "$config" --out "$out" "$@"
test -f "$out/table.md" || { echo "FAIL: no table.md" >&2; exit 1; }
rows=$(($(wc -l < "$out/summary.csv") - 1))
[ "$rows" -eq 4 ] || { echo "FAIL: summary.csv has $rows trials, not 4" >&2; exit 1; }
count() { sed -n "s/^ *\"$1\": \([0-9]*\),\?$/\1/p" "$out/report.json"; }
succeeded=$(count succeeded) crashed=$(count crashed)
[ "$crashed" = 0 ] || { echo "FAIL: $crashed trial(s) crashed" >&2; exit 1; }
[ "$succeeded" = 4 ] || {
  echo "FAIL: $succeeded of 4 trials succeeded:" >&2
  cut -d, -f2,10,11 "$out/summary.csv" >&2
  exit 1
}
echo "ok: 4 of 4 trials succeeded"
