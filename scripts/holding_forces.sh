#!/usr/bin/env bash
# The normal force each paddle must press with to hold the limb still at
# every goal of the given sweeps: the static balance of the limb MuJoCo
# simulates, as the paddle placement reads it (`limbmpc hold`, no physics
# step). Negative: the paddle would have to pull (the trial reports such a
# goal unreachable). Prints one line per distinct goal and the least force.
#   scripts/holding_forces.sh [build-dir] CONFIG...
# e.g. scripts/holding_forces.sh build configs/goal_map_dense.yaml configs/paper_fig4.yaml
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=build
if [ $# -gt 0 ] && [ -d "$1" ]; then build=$1; shift; fi
[ $# -gt 0 ] || { echo "usage: scripts/holding_forces.sh [build-dir] CONFIG..." >&2; exit 2; }
for config in "$@"; do
  "$build/limbmpc" run "$config" --dry-run | awk -F'\t' -v c="$config" 'NR > 2 {print c, $4, $5}'
done | sort -u -k2,3 | while read -r config q0 q1; do
  "$build/limbmpc" hold --config "$config" --q "$q0,$q1" --seconds 0.001 --settle 0 2> /dev/null |
    /usr/bin/python3 -c "
import json, math, sys
j = json.load(sys.stdin)
q = j['q']
fn = [-p['predicted_force'][0] * math.sin(a) + p['predicted_force'][1] * math.cos(a) for p, a in zip(j['paddles'], q)]
print(f'{q[0]:g} {q[1]:g} {fn[0]:.2f} {fn[1]:.2f}')"
done | awk '{print; for (i = 3; i <= 4; ++i) if (min == "" || $i < min) {min = $i; at = $1 " " $2}; n++}
  END {print n " goals; least normal force " min " N at (" at ")"}'
