#!/usr/bin/env bash
# The soft-tissue study (docs/tissue-and-sensing.md, "Soft tissue under the
# paddles"). Builds, then runs with every core, resumably (rerun to finish an
# interrupted run), Table I's 18 trials and Fig. 4's 25 goals with the paddles
# on a rigid limb (human.tissue none, the paper's) and on relaxed and tensed
# tissue, the controller's model blind to the tissue or knowing it
# (model.tissue), for two controllers:
#   paper   the paper's (configs/tissue/table1.yaml, configs/tissue/fig4.yaml)
#   beyond  the same with --with configs/beyond_paper.yaml
# 2 x (90 + 125) = 430 trials. The run folders go to runs/ inside the study's
# folder, which git ignores (a steps.csv per trial); scripts/tissue_report.py
# reads them and writes what is committed: trials.csv (one row per trial, with
# each paddle's peak force over every physics step from its summary.json),
# table1.md, fig4.md, fig4.png and README.md.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/tissue
mkdir -p "$out/runs"
printf 'runs/\n' > "$out/.gitignore"
start=$(date +%s)
run() { build/limbmpc run "$@" --resume; }
run configs/tissue/table1.yaml --out "$out/runs/paper-table1"
run configs/tissue/fig4.yaml --out "$out/runs/paper-fig4"
run configs/tissue/table1.yaml --with configs/beyond_paper.yaml --out "$out/runs/beyond-table1"
run configs/tissue/fig4.yaml --with configs/beyond_paper.yaml --out "$out/runs/beyond-fig4"
end=$(date +%s)

"$py" scripts/tissue_report.py "$out"
limbmpc_write_wall_time "$out/wall_time.txt" studies $((end - start))
"$py" scripts/study_reports.py tissue "$out"  # README.md: every number from trials.csv
cat "$out/table1.md" "$out/wall_time.txt"
