#!/usr/bin/env bash
# Do two limbmpc binaries give the same leg results? Runs the same set with
# each (Table I's 18 trials, the smoke sweep, a generated body with passive
# moments, the kinematic baseline with latency, a 5 s hold, the linear model)
# and compares every file byte for byte, except what records the binary
# rather than the physics: timing.csv, wall_time.json, provenance.yaml,
# report.json, processes/, and summary.json/summary.csv's git_commit and
# git_dirty and physics_us_per_step. Exit 0 when all match.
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
/usr/bin/python3 - "$T/a" "$T/b" <<'PY'
import csv, json, os, sys
a, b = sys.argv[1:3]
skip_files = {"timing.csv", "wall_time.json", "provenance.yaml", "report.json"}
skip_keys = {"git_commit", "git_dirty", "physics_us_per_step"}
same = differ = 0
for root, dirs, files in os.walk(a):
    dirs[:] = [d for d in dirs if d != "processes"]
    for name in sorted(files):
        if name in skip_files:
            continue
        pa = os.path.join(root, name)
        pb = os.path.join(b, os.path.relpath(pa, a))
        if not os.path.exists(pb):
            print("missing in the second:", os.path.relpath(pa, a)); differ += 1; continue
        if name == "summary.json":
            ja, jb = json.load(open(pa)), json.load(open(pb))
            ok = {k: v for k, v in ja.items() if k not in skip_keys} == {k: v for k, v in jb.items() if k not in skip_keys}
        elif name == "summary.csv":
            ra, rb = list(csv.DictReader(open(pa))), list(csv.DictReader(open(pb)))
            strip = lambda rows: [{k: v for k, v in r.items() if k not in skip_keys} for r in rows]
            ok = strip(ra) == strip(rb)
        else:
            ok = open(pa, "rb").read() == open(pb, "rb").read()
        same += ok; differ += not ok
        if not ok:
            print("differs:", os.path.relpath(pa, a))
print(f"{same} files the same, {differ} different")
sys.exit(1 if differ else 0)
PY
