#!/usr/bin/env bash
# The ablation study (results/ablations/README.md). Builds, then runs
# with every core, resumably (rerun to finish an interrupted run):
#   results/ablations/table1/   configs/ablations.yaml: Table I's study, 8 controllers
#   results/ablations/goals/    configs/ablations_goals.yaml: the 25 goals, 8 controllers
# and writes results/ablations/ablations.md (both tables), goal_maps.{png,csv,md}
# (one map per controller, goal by goal) and wall_time.txt.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/ablations
mkdir -p "$out"
start=$(date +%s)
build/limbmpc run configs/ablations.yaml --resume --out "$out/table1"
build/limbmpc run configs/ablations_goals.yaml --resume --out "$out/goals"
end=$(date +%s)

"$py" scripts/plot_goal_map.py "$out/goals" "$out/goal_maps"
{
  echo "# Ablations: every controller on the paper's studies"
  echo
  echo "Made by scripts/ablations.sh; each table is \`limbmpc report\`'s table.md of its run folder."
  echo
  echo "## Goals 1 and 2 with Table I's nine settings (configs/ablations.yaml)"
  echo
  cat "$out/table1/table.md"
  echo
  echo "## The 25 goals of Fig. 4 (configs/ablations_goals.yaml)"
  echo
  cat "$out/goals/table.md"
} > "$out/ablations.md"
limbmpc_write_wall_time "$out/wall_time.txt" studies $((end - start))
"$py" scripts/study_reports.py ablations "$out"  # README.md: every number from the files above
cat "$out/ablations.md" "$out/wall_time.txt"
