#!/usr/bin/env bash
# The sensing robustness study (docs/sensing.md). Builds, then runs
# configs/robustness.yaml with every core, resumably, into
# results/robustness/, plots success, completed holds and peak force against
# each defect's level per controller and goal (robustness.png, from the run's
# summary.csv) and writes README.md (scripts/study_reports.py). After a change
# of configs/robustness.yaml, start afresh: rm -rf results/robustness first.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/robustness
start=$(date +%s)
build/limbmpc run configs/robustness.yaml --resume --out "$out"
end=$(date +%s)
"$py" scripts/plot_robustness.py "$out" "$out/robustness.png"
limbmpc_write_wall_time "$out/wall_time.txt" study $((end - start))
"$py" scripts/study_reports.py robustness "$out"  # README.md: every number from the files above
cat "$out/README.md"
