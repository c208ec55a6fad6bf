#!/usr/bin/env bash
# Sweep benchmark: wall time of a fixed 8-trial sweep (two goals x two
# stiffnesses x two model masses, the smoke sweep's trials) with --jobs 1 and
# --jobs 2 in one run, the speed-up, and each trial's cost against the bare
# physics cost (bare mj_step time from bench_sim x the steps it simulated).
#   bench/bench_sweep.sh [build-dir]
set -euo pipefail
build=${1:-build}
limbmpc="$build/limbmpc"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cat > "$T/sweep.yaml" <<'YAML'
protocol: {hold_time: 2.0, settle_time: 1.0}
sweep:
  goals: [{name: up, q: [0.30, 0.05]}, {name: bend, q: [0.28, -0.18]}]
  variations:
    - name: k
      options:
        - {name: k1000}
        - name: k2000
          set: {"paddles[0].stiffness": 2000, "paddles[1].stiffness": 2000}
    - name: mass
      options: [{name: m100}, {name: m115, set: {model.mass_scale: 1.15}}]
YAML
wall() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); echo "$e - $s" | bc -l; }
one=$(wall "$limbmpc" run "$T/sweep.yaml" --jobs 1 --out "$T/one")
two=$(wall "$limbmpc" run "$T/sweep.yaml" --jobs 2 --out "$T/two")
bare_us=$("$build/bench/bench_sim" --seconds 5 | awk '/bare mj_step/ {print $NF}')
python3 - "$T" "$one" "$two" "$bare_us" <<'PY'
import csv, json, os, sys
T, one, two, bare_us = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
rows = list(csv.DictReader(open(os.path.join(T, "one", "timing.csv"))))
print(f"8-trial sweep: --jobs 1 {one:.2f} s, --jobs 2 {two:.2f} s, speed-up {one / two:.2f}x (nproc {os.cpu_count()})")
print(f"bare mj_step: {bare_us:.2f} us (bench_sim)")
print(f"{'trial':22s} {'wall_s':>8s} {'steps':>8s} {'physics_s':>10s} {'overhead':>9s}")
worst = 0.0
for r in rows:
    s = json.load(open(os.path.join(T, "one", "trials", r["id"], "summary.json")))
    # Steps simulated: the settle before the trial, and the trial itself.
    steps = round((s["simulated_time"] + 1.0) / 0.001)
    physics = steps * bare_us * 1e-6
    wall = float(r["wall_seconds"])
    over = wall / physics - 1.0
    worst = max(worst, over)
    print(f"{r['id']:22s} {wall:8.2f} {steps:8d} {physics:10.2f} {100 * over:+8.1f}%")
print(f"worst per-trial overhead over bare physics: {100 * worst:+.1f}%")
PY
