#!/usr/bin/env bash
# Do two limbmpc binaries give the same leg results? Runs the same set with
# each (Table I's 18 trials, the smoke sweep, a generated body with passive
# moments, the kinematic baseline with latency, a 5 s hold, the linear model)
# and compares every file of both byte for byte, except what records the
# binary rather than the physics: timing.csv, wall_time.json,
# provenance.yaml, report.json and processes/ are left out, and the
# git_commit, git_dirty and physics_us_per_step lines of JSON files and
# columns of CSV files are taken out before comparing. Exit 0 when all match.
#   scripts/compare_outputs.sh OLD_REPO_OR_BINARY NEW_REPO_OR_BINARY
# (a repository means its build/limbmpc; configs are read from this checkout).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
binary() { if [ -d "$1" ]; then echo "$1/build/limbmpc"; else echo "$1"; fi; }
a=$(binary "$1"); b=$(binary "$2")
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
outputs() {
  local bin=$1 out=$2
  # A failing trial exits 1 but is a result like any other: compared, not fatal.
  "$bin" run configs/paper_table1.yaml --jobs "$(nproc)" --out "$out/t1" > /dev/null 2>&1 || true
  "$bin" run configs/smoke_sweep.yaml --out "$out/smoke" > /dev/null 2>&1 || true
  "$bin" trial --set human.preset=female_p05 --set human.passive_moments=riener_edrich --out "$out/f" > /dev/null 2>&1 || true
  "$bin" trial --set controller.type=kinematic --set sensing.latency=0.1 --out "$out/k" > /dev/null 2>&1 || true
  "$bin" hold --q 0.628,0.385 --seconds 5 2> /dev/null | grep -v us_per_step > "$out/hold.json" || true
  "$bin" model --q 0.2,-0.1 > "$out/model.json" 2> /dev/null || true
}
outputs "$a" "$T/a"
outputs "$b" "$T/b"
/usr/bin/python3 scripts/lib/compare_trees.py "$T/a" "$T/b" \
  --skip-file timing.csv --skip-file wall_time.json --skip-file provenance.yaml --skip-file report.json \
  --skip-dir processes --skip-key git_commit --skip-key git_dirty --skip-key physics_us_per_step
