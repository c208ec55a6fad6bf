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
/usr/bin/python3 - "$T/a" "$T/b" <<'PY'
import csv, io, os, sys
a, b = sys.argv[1:3]
skip_files = {"timing.csv", "wall_time.json", "provenance.yaml", "report.json"}
skip_keys = ("git_commit", "git_dirty", "physics_us_per_step")


def files(top):
    out = set()
    for root, dirs, names in os.walk(top):
        dirs[:] = [d for d in dirs if d != "processes"]
        out |= {os.path.relpath(os.path.join(root, n), top) for n in names if n not in skip_files}
    return out


def text(path):
    """The file's bytes as text, less what names the binary: JSON lines of
    skip_keys, CSV columns of skip_keys (the rest of each row as written)."""
    data = open(path, "rb").read().decode()
    if path.endswith(".json"):
        return "".join(l for l in data.splitlines(True) if not any(f'"{k}"' in l for k in skip_keys))
    if path.endswith(".csv") and any(k in data.split("\n", 1)[0] for k in skip_keys):
        rows = list(csv.reader(io.StringIO(data)))
        keep = [i for i, c in enumerate(rows[0]) if c not in skip_keys]
        out = io.StringIO()
        csv.writer(out, lineterminator="\n").writerows([[r[i] for i in keep] for r in rows])
        return out.getvalue()
    return data


same = differ = 0
for rel in sorted(files(a) | files(b)):
    pa, pb = os.path.join(a, rel), os.path.join(b, rel)
    if not (os.path.exists(pa) and os.path.exists(pb)):
        print("only in one:", rel)
        differ += 1
        continue
    ok = text(pa) == text(pb)
    same += ok
    differ += not ok
    if not ok:
        print("differs:", rel)
print(f"{same} files the same, {differ} different")
sys.exit(1 if differ else 0)
PY
