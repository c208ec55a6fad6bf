#!/usr/bin/env bash
# The hold study (issue "The goal map", item 1): trials on the near-extension
# goals and some others, for the controllers and ablations compared in
# results/hold_study/README.md. One trial at a time, niced.
# Usage: scripts/hold_study.sh OUT [controllers|ablations|gains|all]
set -euo pipefail
out=${1:?usage: hold_study.sh OUT [controllers|ablations|gains|all]}
what=${2:-all}
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/limbmpc
leg=$here/configs/paper_leg.yaml
near=("0.471,0.35" "0.628,0.55" "0.785,0.7")
others=("0.628,0.385" "0.471,-0.443" "0.314,0.2" "0.785,0.35" "0.628,-0.6")

trial() {  # name goal [--set ...]
  local name=$1 goal=$2; shift 2
  local dir=$out/$name/t${goal/,/_s}
  [ -f "$dir/summary.json" ] && return 0
  mkdir -p "$(dirname "$dir")"
  nice -n 15 "$bin" trial --config "$leg" --set "protocol.goal=[$goal]" "$@" --out "$dir" > /dev/null 2>&1 || true
}

if [ "$what" = controllers ] || [ "$what" = all ]; then
  for g in "${near[@]}" "${others[@]}"; do
    trial paper_mpc "$g"
    trial velocity_mpc "$g" --set controller.type=velocity_mpc
  done
fi
if [ "$what" = ablations ] || [ "$what" = all ]; then
  for g in "${near[@]}" "0.628,0.385"; do
    trial abl_mu0.05 "$g" --set controller.limits.mu=0.05
    trial abl_mu0.3 "$g" --set controller.limits.mu=0.3
    trial abl_no_cone "$g" --set controller.type=paper_mpc_no_friction_cone
    trial abl_geometric "$g" --set controller.geometric_stiffness=true
    trial abl_com0.66 "$g" --set "leg.links[1].com_fraction=0.66"
    trial abl_energy "$g" --set model.gravity_form=energy_gradient
    trial abl_rate1.5 "$g" --set controller.rate_hz=1.5
    trial abl_hinge40 "$g" --set scene.paddle_hinge_damping=40
    trial abl_k2000 "$g" --set "paddles[0].stiffness=2000" --set "paddles[0].damping=849" \
      --set "paddles[1].stiffness=2000" --set "paddles[1].damping=849"
    trial abl_beta5000 "$g" --set controller.weights.beta=5000
  done
fi
if [ "$what" = gains ] || [ "$what" = all ]; then
  # k per step at 3 Hz: the option is per second, 3 k.
  for k in 1 2 4 5; do
    for g in "${near[@]}" "${others[@]}"; do
      trial "velocity_mpc_k$k" "$g" --set controller.type=velocity_mpc --set controller.velocity_mpc.velocity_gain=$((3 * k))
    done
  done
fi
# The report, when OUT is a study folder's trials/ beside the analysis
# (results/hold_study/trials): every number from that folder's files.
study_dir=$(dirname "$out")
if [ -f "$study_dir/grid_analytic.csv" ] && [ -f "$study_dir/trials_summary.csv" ]; then
  /usr/bin/python3 "$here/scripts/study_reports.py" hold_study "$study_dir"
fi
