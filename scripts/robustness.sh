#!/usr/bin/env bash
# The sensing robustness study (README "Imperfect sensing"). Builds, then runs
# configs/robustness.yaml with every core, resumably, into
# results/robustness/, and plots success rate and peak force against each
# defect's level (robustness.png, from the run's table.csv).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/robustness
start=$(date +%s)
build/limbmpc run configs/robustness.yaml --resume --out "$out"
end=$(date +%s)
"$py" scripts/plot_robustness.py "$out/table.csv" "$out/robustness.png"
limbmpc_write_wall_time "$out/wall_time.txt" study $((end - start))
"$py" scripts/study_reports.py robustness "$out"  # README.md: every number from the files above
cat "$out/table.md" "$out/wall_time.txt"
