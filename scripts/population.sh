#!/usr/bin/env bash
# The population study (docs/bodies.md, results/population/README.md). Builds, then runs, with
# every core and resumably, configs/population.yaml into results/population/
# and configs/population_bmi30.yaml into results/population_bmi30/, and
# writes each folder's population.csv, bodies.md and population.png.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
for study in population population_bmi30; do
  out=$(limbmpc_results_dir)/$study
  start=$(date +%s)
  build/limbmpc run configs/$study.yaml --resume --out "$out"
  end=$(date +%s)
  "$py" scripts/population_tables.py "$out"
  "$py" scripts/plot_population.py "$out"
  [ "$study" = population ] &&  # one trial of a woman's Goal 2, where the paddles' forces pass the discomfort level
    "$py" scripts/plot_trial.py "$out/trials/goal2-female_p50-healthy-h" "$out/goal2_female_p50.png"
  limbmpc_write_wall_time "$out/wall_time.txt" study $((end - start))
  "$py" scripts/study_reports.py "$study" "$out"  # README.md: every number from the files above
done
