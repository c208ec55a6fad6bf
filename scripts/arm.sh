#!/usr/bin/env bash
# The arm (docs/arm.md, results/arm/README.md). Builds, then runs with every core, resumably
# (rerun to finish an interrupted run):
#   results/arm/goal_map/   configs/arm_goal_map.yaml: 20 arm goals, the paper's
#                           controller, the same with a 1 N force floor, and
#                           beyond_paper's settings with it (60 trials)
#   results/arm/table1/     configs/arm_table1.yaml: Table I's nine settings on
#                           two arm goals (18 trials)
# then, with the same binary, the arm's static balance at every goal
# (`limbmpc hold`: the holding forces the placement predicts, and 5 s of
# holding them in MuJoCo without the MPC) and a side view of every goal pose
# (`limbmpc render`), and writes holding.csv, goal_map.{png,md,csv},
# table1.md, goal_poses.png and wall_time.txt.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/arm
mkdir -p "$out/poses" "$out/holds"
start=$(date +%s)
build/limbmpc run configs/arm_goal_map.yaml --resume --out "$out/goal_map"
build/limbmpc run configs/arm_table1.yaml --resume --out "$out/table1"
# One hold and one render per goal of the map, from the run's own list.
build/limbmpc run configs/arm_goal_map.yaml --dry-run | awk -F'\t' 'NR > 2 && $3 == "paper" {print $2, $4, $5}' |
  while read -r id q0 q1; do
    goal=${id%-paper}
    build/limbmpc hold --config configs/arm.yaml --q "$q0,$q1" --seconds 5 > "$out/holds/$goal.json" || true
    build/limbmpc render --config configs/arm.yaml --q "$q0,$q1" --time 0 --out "$out/poses/$goal.png" 2> /dev/null
  done
end=$(date +%s)

"$py" scripts/plot_arm.py "$out"
limbmpc_write_wall_time "$out/wall_time.txt" studies $((end - start))
"$py" scripts/study_reports.py arm "$out"  # README.md: every number from the files above
cat "$out/goal_map.md" "$out/table1.md" "$out/wall_time.txt"
