#!/usr/bin/env bash
# The planning study (issue "Plan ahead and learn the person", docs/planning.md):
# eight controllers on four scenarios, each pair one run folder
#   results/planning/<scenario>/<controller>/
# (summary.csv, timing.csv, table.md, manifest; the per-trial folders are not
# committed: results/planning/.gitignore), then scripts/planning_report.py
# writes each run's trials_brief.csv (one line per trial: the outcome, the
# solve times and the adaptive estimates, taken from the trial folders) and
# results/planning/README.md from those files.
#   scripts/planning.sh [SCENARIO...]   (default: arm table1_30 edge passive)
# Scenarios (configs/planning_<scenario>.yaml): passive (8 trials), table1_30
# (18), edge (17), arm (20). Resumable: rerun to finish an interrupted run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=${LIMBMPC_RESULTS_DIR:-results}/planning
jobs=${LIMBMPC_JOBS:-2}
bin=${LIMBMPC_BIN:-build/limbmpc}  # a copy of the binary keeps a long run safe from rebuilds
[ -x "$bin" ] || { echo "$bin is missing: build it first" >&2; exit 2; }
[ $# -eq 0 ] && set -- arm table1_30 edge passive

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

start=$(date +%s)
for scenario in "$@"; do
  config=configs/planning_$scenario.yaml
  [ -f "$config" ] || { echo "unknown scenario: $scenario" >&2; exit 2; }
  for entry in "${controllers[@]}"; do
    name=${entry%%|*}
    sets=()
    for kv in ${entry#*|}; do sets+=(--set "$kv"); done
    echo "== $scenario / $name" >&2
    "$bin" run "$config" "${sets[@]}" --jobs "$jobs" --resume --out "$out/$scenario/$name" > /dev/null
  done
done
end=$(date +%s)
echo "$(( end - start )) s for: $*" > "$out/last_run_seconds.txt"
/usr/bin/python3 scripts/planning_report.py "$out"
