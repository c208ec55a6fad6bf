#!/usr/bin/env bash
# The planning study (issue "Plan ahead and learn the person", docs/planning.md):
# eight controllers on six scenarios, each pair one run folder
#   results/planning/<scenario>/<controller>/
# (summary.csv, timing.csv, table.md, manifest; the per-trial folders are not
# committed: results/planning/.gitignore), then scripts/planning_report.py
# writes each run's trials_brief.csv (one line per trial: the outcome, the
# solve times and the adaptive estimates, taken from the trial folders) and
# results/planning/README.md from those files.
#   scripts/planning.sh [SCENARIO | SCENARIO/CONTROLLER ...]
# Scenarios (configs/planning_<scenario>.yaml): passive (8 trials), table1_30
# (18), edge (17), arm (20), dense (the dense leg map, 134 goals), and
# population (configs/population.yaml as it is: 108 trials, six bodies with
# and without passive moments). Resumable: rerun to finish an interrupted run.
# With no arguments every scenario with every controller (48 runs, about
# 20 min on an idle 2-core machine), most important first (PRIORITY below;
# results/planning/README.md lists any run that is missing).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=${LIMBMPC_RESULTS_DIR:-results}/planning
jobs=${LIMBMPC_JOBS:-2}
bin=${LIMBMPC_BIN:-build/limbmpc}  # a copy of the binary keeps a long run safe from rebuilds
[ -x "$bin" ] || { echo "$bin is missing: build it first" >&2; exit 2; }
mkdir -p "$out"
cat > "$out/.gitignore" <<'GITIGNORE'
# Per-trial folders (steps.csv and friends, ~40 kB a trial) stay out of git:
# scripts/planning_report.py keeps what the README needs of them in each
# run's trials_brief.csv. Rerun scripts/planning.sh to regenerate them.
*/*/trials/
*/*/processes/
*/*/*.lock
*/*/.locks/
GITIGNORE

# name | --set overrides (space-separated key=value)
controllers=(
  "paper_mpc|controller.type=paper_mpc"
  "tracking_mpc|controller.type=tracking_mpc controller.tracking_mpc.velocity_gain=9"
  "horizon3|controller.type=horizon_mpc controller.horizon_mpc.stages=3"
  "horizon5|controller.type=horizon_mpc controller.horizon_mpc.stages=5"
  "horizon10|controller.type=horizon_mpc controller.horizon_mpc.stages=10"
  "horizon5_relin|controller.type=horizon_mpc controller.horizon_mpc.stages=5 controller.horizon_mpc.relinearise=true"
  "adaptive|controller.type=adaptive_mpc"
  "combined|controller.type=adaptive_mpc controller.adaptive_mpc.stages=5 controller.adaptive_mpc.velocity_gain=9"
)

PRIORITY=(
  table1_30/paper_mpc table1_30/adaptive arm/paper_mpc arm/tracking_mpc arm/horizon5 arm/adaptive arm/combined
  table1_30/combined table1_30/tracking_mpc table1_30/horizon5 edge/tracking_mpc edge/combined edge/horizon5
  table1_30/horizon3 table1_30/horizon10 table1_30/horizon5_relin passive/paper_mpc passive/adaptive
  edge/paper_mpc passive/combined edge/horizon10 edge/horizon5_relin arm/horizon3 arm/horizon10 arm/horizon5_relin
  edge/horizon3 edge/adaptive passive/tracking_mpc passive/horizon3 passive/horizon5 passive/horizon10
  passive/horizon5_relin dense population
)
[ $# -eq 0 ] && set -- "${PRIORITY[@]}"

start=$(date +%s)
for arg in "$@"; do
  scenario=${arg%%/*}
  config=configs/planning_$scenario.yaml
  [ "$scenario" = population ] && config=configs/population.yaml
  [ -f "$config" ] || { echo "unknown scenario: $scenario" >&2; exit 2; }
  for entry in "${controllers[@]}"; do
    name=${entry%%|*}
    [ "$arg" = "$scenario" ] || [ "$arg" = "$scenario/$name" ] || continue
    sets=()
    for kv in ${entry#*|}; do sets+=(--set "$kv"); done
    echo "== $scenario / $name" >&2
    "$bin" run "$config" "${sets[@]}" --jobs "$jobs" --resume --out "$out/$scenario/$name" > /dev/null
  done
done
end=$(date +%s)
echo "$(( end - start )) s for: $*" > "$out/last_run_seconds.txt"
/usr/bin/python3 scripts/planning_report.py "$out"
