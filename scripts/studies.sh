#!/usr/bin/env bash
# Runs every study script, one after the other, into results/ (or
# $LIMBMPC_RESULTS_DIR): scripts/reproduce.sh (paper), goal_map.sh (beyond),
# ablations.sh, robustness.sh, population.sh (population, population_bmi30),
# arm.sh, hold_study.sh (hold_study/trials, the controllers' trials),
# limbs.sh, tissue.sh, robustness_filter.sh, python_baseline.sh (python) and
# planning.sh (scripts/lib/studies.sh lists them).
# scripts/check_results.sh [STUDY...] regenerates them into a scratch
# folder and compares with the committed results/ instead.
#   scripts/studies.sh [STUDY...]     (default: all of them)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh
source scripts/lib/studies.sh

[ $# -eq 0 ] && set -- "${LIMBMPC_STUDIES[@]}"
for study in "$@"; do
  limbmpc_study_known "$study" || { echo "unknown study: $study (known: ${LIMBMPC_STUDIES[*]})" >&2; exit 2; }
done
for study in "$@"; do
  echo "== $study" >&2
  limbmpc_run_study "$study"
done
