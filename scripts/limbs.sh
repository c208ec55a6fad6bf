#!/usr/bin/env bash
# The leg on two and on three supports (models/README.md, "Limbs"). Builds, then
# runs with every core, resumably (rerun to finish an interrupted run), Fig. 4's
# 25 goals and Table I's 18 trials on three limbs:
#   two_paddles    the paper's leg (configs/paper_fig4.yaml, configs/paper_table1.yaml)
#   three_paddles  the same two links with a third paddle under the heel, foot welded
#                  (configs/limbs/fig4_three_paddles.yaml, table1_three_paddles.yaml)
#   three_links    thigh, shank and foot, ankle hinged, the heel paddle on the foot
#                  (configs/limbs/fig4_three_links.yaml, table1_three_links.yaml)
# The run folders go to runs/ inside the study's folder, which git ignores (their
# steps.csv are 100+ files per limb); scripts/limbs_report.py reads them and writes
# what is committed: trials.csv (one row per trial, with each paddle's peak normal
# force from its steps.csv), table1.md, fig4.md, fig4.png and README.md.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

py=/usr/bin/python3
out=$(limbmpc_results_dir)/limbs
mkdir -p "$out/runs"
printf 'runs/\n' > "$out/.gitignore"
start=$(date +%s)
run() { build/limbmpc run "$1" --resume --out "$out/runs/$2"; }
run configs/paper_fig4.yaml two_paddles-fig4
run configs/paper_table1.yaml two_paddles-table1
run configs/limbs/fig4_three_paddles.yaml three_paddles-fig4
run configs/limbs/table1_three_paddles.yaml three_paddles-table1
run configs/limbs/fig4_three_links.yaml three_links-fig4
run configs/limbs/table1_three_links.yaml three_links-table1
end=$(date +%s)

"$py" scripts/limbs_report.py "$out"
limbmpc_write_wall_time "$out/wall_time.txt" studies $((end - start))
cat "$out/table1.md" "$out/wall_time.txt"
