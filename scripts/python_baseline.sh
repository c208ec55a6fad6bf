#!/usr/bin/env bash
# The learning baseline (issue 21): augmented random search on a linear
# policy over LimbEnv (examples/python/random_search.py), trained to lift
# the leg to Goal 1, then run as a Python controller against the paper's
# MPC on Fig. 4's 25 goals (configs/paper_fig4.yaml). Writes
# results/python/: ars/learning_curve.csv and policy.json, goals25/ (each
# controller's summary.csv and their comparison), the plots and README.md,
# the report, written from those files. The run folders (per-trial
# steps.csv) go to results/python/runs/, which git ignores.
#   scripts/python_baseline.sh            # the budget below
#   ARS_ARGS="--iterations 4" scripts/python_baseline.sh   # a quicker look
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
limbmpc_study_setup
limbmpc_ensure_packages "${LIMBMPC_PYTHON_PACKAGES[@]}"
cmake -S . -B build -DLIMBMPC_BUILD_PYTHON=ON > /dev/null  # the studies' build/ leaves it out
cmake --build build -j"$(nproc)" --target limbmpc_python

out=$(limbmpc_results_dir)/python
# The run folders beside the results, git-ignored, so that a run into a
# scratch folder (scripts/check_results.sh python) starts from nothing.
runs=$out/runs
# Fresh every time: the trials' resume key is the config, not the policy,
# so trials of an earlier policy must not be kept.
rm -rf "$runs"
mkdir -p "$runs"
printf 'runs/\n' > "$out/.gitignore"
export PYTHONPATH=$PWD/build/python
py=/usr/bin/python3
start=$(date +%s)
# shellcheck disable=SC2086
$py examples/python/random_search.py --out "$out/ars" ${ARS_ARGS:-}
$py scripts/python_baseline.py evaluate --policy "$out/ars/policy.json" --runs "$runs" --out "$out/goals25"
limbmpc_write_wall_time "$out/wall_time.txt" "scripts/python_baseline.sh" "$(( $(date +%s) - start ))"
$py scripts/python_baseline.py report "$out"
