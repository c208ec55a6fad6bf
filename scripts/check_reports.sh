#!/usr/bin/env bash
# Is each study's report the one its committed files give? Regenerates
# results/<study>/README.md from the files in results/<study>/ alone
# (scripts/study_reports.py: no trial is run, a second or two in all) into a
# scratch file and compares it with the committed README.md. Lists the
# reports that differ, with the diff, and exits 1 if any does.
#   scripts/check_reports.sh [STUDY...]   (default: every study with a report)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

studies=("$@")
[ ${#studies[@]} -eq 0 ] && studies=(paper beyond ablations robustness population population_bmi30 arm hold_study limbs tissue robustness_filter)
scratch=$(mktemp -d -t limbmpc-reports.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
status=0
for study in "${studies[@]}"; do
  committed=results/$study/README.md
  if [ ! -f "$committed" ]; then
    echo "$study: no $committed"
    status=1
    continue
  fi
  if ! /usr/bin/python3 scripts/study_reports.py "$study" "results/$study" --out "$scratch/$study.md"; then
    echo "$study: scripts/study_reports.py failed"
    status=1
    continue
  fi
  if diff -u --label "$committed (committed)" --label "$committed (from its files)" "$committed" "$scratch/$study.md"; then
    echo "$study: the report is its files'"
  else
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "check_reports: every report is the one its files give" ||
  echo "check_reports: reports differ from their files (rerun scripts/study_reports.py STUDY, or the study)"
exit "$status"
