#!/usr/bin/env bash
# Do the committed results still come out of this code? Regenerates each
# study into a scratch folder (its script with LIMBMPC_RESULTS_DIR set, so
# results/ is not touched) and compares every file with the committed
# results/<folder>/ byte for byte (scripts/lib/compare_trees.py), less what
# records the commit, the host, the date or the time taken: timing.csv,
# cost.md (the arm's overheads, from timing.csv), wall_time.json,
# wall_time.txt, provenance.yaml, processes/ and runs/ (a
# study's uncommitted run folders: results/limbs/runs, results/tissue/runs,
# results/robustness_filter/runs and results/python/runs) are left out,
# and so is each study's README.md (it quotes commits and wall times; that it
# is the one its files give is scripts/check_reports.sh's check),
# and the git_commit, git_dirty, commits, physics_us_per_step, wall_seconds,
# limbmpc_commit, overhead and solve_*_s entries of JSON and CSV files (commits
# and timings) are taken out before comparing; so is planning's
# last_run_seconds.txt. Lists what differs
# (files, then the first differing numbers of each) and exits 1 if anything
# does, 2 for a study that could not be run.
#   scripts/check_results.sh [STUDY...]   (default: every study; scripts/studies.sh lists them)
# The scratch folder is removed when everything matches, else kept and named
# (LIMBMPC_CHECK_DIR chooses it). hold_study compares only the trials
# results/hold_study/trials holds (a selection of what hold_study.sh makes),
# planning only the files results/planning holds (not the per-trial folders).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh
source scripts/lib/studies.sh

[ $# -eq 0 ] && set -- "${LIMBMPC_STUDIES[@]}"
for study in "$@"; do
  limbmpc_study_known "$study" || { echo "unknown study: $study (known: ${LIMBMPC_STUDIES[*]})" >&2; exit 2; }
done
scratch=${LIMBMPC_CHECK_DIR:-$(mktemp -d -t limbmpc-check.XXXXXX)}
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)

status=0
declare -A done_folders=()
for study in "$@"; do
  folders=$(limbmpc_study_folders "$study")
  first=${folders%% *}
  if [ -z "${done_folders[$first]:-}" ]; then
    start=$(date +%s)
    echo "== $study: regenerating into $scratch (log: $scratch/$study.log)"
    if ! LIMBMPC_RESULTS_DIR=$scratch limbmpc_run_study "$study" > "$scratch/$study.log" 2>&1; then
      echo "$study: its script failed; the end of $scratch/$study.log:"
      tail -n 20 "$scratch/$study.log"
      status=2
      continue
    fi
    echo "$study: regenerated in $(($(date +%s) - start)) s"
    for f in $folders; do done_folders[$f]=1; done
  fi
  compare_folders=$folders
  [ "$study" = population_bmi30 ] && compare_folders=$study
  for f in $compare_folders; do
    only=()
    # hold_study's check regenerates its trials only (the analytic files are
    # study/hold_map's): the committed trials against the fresh ones.
    [ "$study" = hold_study ] && { f=hold_study/trials; only=(--only-in-a); }
    # planning commits each run's summaries, not its per-trial folders.
    [ "$study" = planning ] && only=(--only-in-a)
    echo "-- results/$f against the fresh run"
    if ! /usr/bin/python3 scripts/lib/compare_trees.py "results/$f" "$scratch/$f" "${only[@]}" \
        --label-a committed --label-b fresh --details 8 \
        --skip-file timing.csv --skip-file cost.md --skip-file last_run_seconds.txt --skip-file wall_time.json --skip-file wall_time.txt \
        --skip-file provenance.yaml --skip-file README.md --skip-dir processes --skip-dir runs \
        --skip-key git_commit --skip-key git_dirty --skip-key commits --skip-key physics_us_per_step \
        --skip-key wall_seconds --skip-key limbmpc_commit \
        --skip-key overhead --skip-key solve_median_s --skip-key solve_p99_s --skip-key solve_max_s; then
      [ "$status" -eq 0 ] && status=1
    fi
  done
done
if [ "$status" -eq 0 ]; then
  rm -rf "$scratch"
  echo "check_results: $* match the committed results"
else
  echo "check_results: differences or failures (status $status); the fresh files are in $scratch"
fi
exit "$status"
