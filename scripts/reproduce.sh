#!/usr/bin/env bash
# The paper reproduction: installs what is missing, builds, runs the 25-goal
# study (Fig. 4) and the 18-trial study (Table I) with every core, and writes
# results/paper/: the two run folders, table1.csv, table1.md, fig4.csv, the
# plots, one rendered frame per goal pose (Fig. 5) and a filmstrip of the
# Goal 1 and Goal 2 nominal trials (Fig. 3).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup

# Debian's interpreter: python3-matplotlib installs for /usr/bin/python3, which
# need not be the python3 first on PATH.
py=/usr/bin/python3
out=$(limbmpc_results_dir)/paper
mkdir -p "$out"
rm -rf "$out/fig4" "$out/table1"
start=$(date +%s)
build/limbmpc run configs/paper_fig4.yaml --out "$out/fig4"
build/limbmpc run configs/paper_table1.yaml --out "$out/table1"
end=$(date +%s)

"$py" scripts/paper_tables.py "$out"
"$py" scripts/plot_fig4.py "$out/fig4.csv" "$out/fig4.png"
for goal in goal1 goal2; do
  "$py" scripts/plot_trial.py "$out/table1/trials/$goal-k1000" "$out/${goal}_nominal.png"
done
for goal in goal1 goal2; do  # like the paper's Fig. 3: start, lift, goal, lower, end
  build/limbmpc filmstrip "$out/table1/trials/$goal-k1000" --out "$out/${goal}_filmstrip.png"
done
build/limbmpc render --q 0.628,0.385 --out "$out/goal1_pose.png"
build/limbmpc render --q 0.471,-0.443 --out "$out/goal2_pose.png"
# Wall time apart from the tables: it depends on the machine.
limbmpc_write_wall_time "$out/wall_time.txt" studies $((end - start))
"$py" scripts/study_reports.py paper "$out"  # README.md: every number from the files above
cat "$out/table1.md"
cat "$out/wall_time.txt"
