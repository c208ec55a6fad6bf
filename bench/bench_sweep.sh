#!/usr/bin/env bash
# Sweep benchmark: wall time of a fixed 8-trial sweep (two goals x two
# stiffnesses x two model masses, the smoke sweep's trials) with --jobs 1 and
# --jobs 2 in one run, the speed-up, and each trial's cost against its own
# physics: the wall time spent inside MuJoCo's step during that trial, timed
# in the same process on the same states (timing.csv, physics_seconds), so
# the reference sees the trial's own contacts. Overhead = wall / physics - 1.
# With "arm", the same sweep on the arm (limb: right_arm, two arm goals); with
# "three_paddles" or "three_links", on the leg with a heel paddle or with its
# ankle articulated (the goals' foot along the shank; k2000 stiffens every paddle).
#   bench/bench_sweep.sh [build-dir] [arm|three_paddles|three_links]
set -euo pipefail
build=${1:-build}
limb=${2:-leg}
limbmpc="$build/limbmpc"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
# The same sweep for either limb: only the limb line and the two goals differ.
stiff='"paddles[0].stiffness": 2000, "paddles[1].stiffness": 2000'
case $limb in
  arm)
    limb_line='limb: right_arm'
    goals='[{name: up, q: [0.3, 0.5]}, {name: bend, q: [0.25, 0.7]}]' ;;
  three_paddles)
    limb_line='limb: right_leg_heel'
    goals='[{name: up, q: [0.30, 0.05]}, {name: bend, q: [0.28, -0.18]}]'
    stiff="$stiff"', "paddles[2].stiffness": 2000' ;;
  three_links)
    limb_line='limb: right_leg_three_links'
    goals='[{name: up, q: [0.30, 0.05, 0.05]}, {name: bend, q: [0.28, -0.18, -0.18]}]'
    stiff="$stiff"', "paddles[2].stiffness": 2000' ;;
  leg)
    limb_line=''
    goals='[{name: up, q: [0.30, 0.05]}, {name: bend, q: [0.28, -0.18]}]' ;;
  *) echo "bench_sweep.sh: unknown limb '$limb' (leg, arm, three_paddles, three_links)" >&2; exit 2 ;;
esac
cat > "$T/sweep.yaml" <<YAML
$limb_line
protocol: {hold_time: 2.0, settle_time: 1.0}
sweep:
  goals: $goals
  variations:
    - name: k
      options:
        - {name: k1000}
        - name: k2000
          set: {$stiff}
    - name: mass
      options: [{name: m100}, {name: m115, set: {model.mass_scale: 1.15}}]
YAML
wall() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); echo "$e - $s" | bc -l; }
one=$(wall "$limbmpc" run "$T/sweep.yaml" --jobs 1 --out "$T/one")
two=$(wall "$limbmpc" run "$T/sweep.yaml" --jobs 2 --out "$T/two")
LIMB=$limb python3 - "$T" "$one" "$two" <<'PY'
import csv, os, sys
T, one, two = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
print(f"8-trial sweep ({os.environ.get('LIMB', 'leg')}): --jobs 1 {one:.2f} s, --jobs 2 {two:.2f} s, speed-up {one / two:.2f}x (nproc {os.cpu_count()})")
for run in ("one", "two"):
    rows = list(csv.DictReader(open(os.path.join(T, run, "timing.csv"))))
    print(f"--jobs {1 if run == 'one' else 2}: {'trial':20s} {'wall_s':>8s} {'physics_s':>10s} {'steps':>7s} {'us/step':>8s} {'overhead':>9s}")
    worst = 0.0
    for r in rows:
        wall, phys, over = float(r["wall_seconds"]), float(r["physics_seconds"]), float(r["overhead"])
        worst = max(worst, over)
        print(f"           {r['id']:20s} {wall:8.2f} {phys:10.2f} {int(r['physics_steps']):7d} {float(r['us_per_step']):8.2f} {100 * over:+8.1f}%")
    print(f"           worst per-trial overhead over its own physics: {100 * worst:+.1f}%")
PY
