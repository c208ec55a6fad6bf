#!/usr/bin/env bash
# The angle filter against angle noise (docs/tissue-and-sensing.md, "The angle
# filter"). Builds, then runs configs/robustness_filter.yaml with every core,
# resumably, into results/robustness_filter/runs/ (git ignores it: a steps.csv
# per trial), then configs/robustness_filter_kalman.yaml (the Kalman filter's
# process noise at sigma 0.01 rad) into runs/kalman_scan/, copies their
# summary.csv up (summary.csv, kalman_scan.csv) beside the report and writes README.md
# (scripts/study_reports.py robustness_filter), which says whether issue 22's
# target at sigma 0.01 rad is met. After a change of the config, start
# afresh: rm -rf results/robustness_filter/runs first.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/robustness_filter
mkdir -p "$out/runs"
printf 'runs/\n' > "$out/.gitignore"
start=$(date +%s)
build/limbmpc run configs/robustness_filter.yaml --resume --out "$out/runs/sweep"
build/limbmpc run configs/robustness_filter_kalman.yaml --resume --out "$out/runs/kalman_scan"
end=$(date +%s)
cp "$out/runs/sweep/summary.csv" "$out/summary.csv.tmp" && mv "$out/summary.csv.tmp" "$out/summary.csv"
cp "$out/runs/kalman_scan/summary.csv" "$out/kalman_scan.csv.tmp" && mv "$out/kalman_scan.csv.tmp" "$out/kalman_scan.csv"
limbmpc_write_wall_time "$out/wall_time.txt" study $((end - start))
"$py" scripts/study_reports.py robustness_filter "$out"  # README.md: every number from summary.csv
cat "$out/README.md"
