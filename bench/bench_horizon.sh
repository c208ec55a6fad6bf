#!/usr/bin/env bash
# horizon_mpc's condensed QPs (issue "Plan ahead"): bench_qp --horizon N on
# the QPs recorded from six MuJoCo trials, the active-set solver (cold and
# warm) beside NLopt's SLSQP in the same run, written with the machine, its
# load and the commit to results/bench/horizon_qp.md.
#   bench/bench_horizon.sh [build-dir] [N] [repeats]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
stages=${2:-10}
repeats=${3:-100}
out=results/bench/horizon_qp.md
tmp=$(mktemp); trap 'rm -f "$tmp"' EXIT
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
"$build/bench/bench_qp" --horizon "$stages" --repeats "$repeats" > "$tmp"
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
{
  echo "# horizon_mpc's QP: active-set solver vs SLSQP (N = $stages)"
  echo
  echo "Written by \`bench/bench_horizon.sh $build $stages $repeats\` (\`$build/bench/bench_qp --horizon $stages --repeats $repeats\`)."
  echo
  echo "- commit: $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src bench || echo ' (with uncommitted changes)')"
  echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(uname -sr)"
  echo "- load average (1, 5, 15 min) before: $load_before; after: $load_after (timings move with it)"
  echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo
  cat "$tmp"
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
