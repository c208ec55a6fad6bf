#!/usr/bin/env bash
# Beyond the paper: the goal map (results/beyond/README.md). Builds, then
# runs with every core, resumably (rerun to finish an interrupted run):
#   results/beyond/goal_map/   configs/goal_map_dense.yaml: 134 goals, the paper's
#                              controller and beyond_paper's (268 trials)
#   results/beyond/fig4/       the paper's 25 goals with configs/beyond_paper.yaml
#   results/beyond/table1/     the paper's Table I study with configs/beyond_paper.yaml
# and writes goal_map.{png,csv,md} (both maps side by side, goal by goal),
# fig4.csv, fig4.png, table1.{csv,md} and wall_time.txt beside them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/beyond
mkdir -p "$out"
start=$(date +%s)
build/limbmpc run configs/goal_map_dense.yaml --resume --out "$out/goal_map"
build/limbmpc run configs/paper_fig4.yaml --with configs/beyond_paper.yaml --resume --out "$out/fig4"
build/limbmpc run configs/paper_table1.yaml --with configs/beyond_paper.yaml --resume --out "$out/table1"
end=$(date +%s)

"$py" scripts/plot_goal_map.py "$out/goal_map" "$out/goal_map" paper beyond
"$py" scripts/paper_tables.py "$out"
"$py" scripts/plot_fig4.py "$out/fig4.csv" "$out/fig4.png" "limbmpc beyond_paper: the paper's 25 goals"
limbmpc_write_wall_time "$out/wall_time.txt" studies $((end - start))
"$py" scripts/study_reports.py beyond "$out"  # README.md: every number from the files above
cat "$out/goal_map.md" "$out/table1.md" "$out/wall_time.txt"
