#!/usr/bin/env bash
# Runs one benchmark and writes its table to results/bench/NAME.md, with the
# machine, its load before and after, the date and the commit (and whether
# the tree was dirty) above the benchmark's own output, verbatim. The docs
# quote these files; no benchmark figure is typed anywhere else.
#   bench/run.sh NAME [BUILD_DIR] [ARGS...]
# NAME: qp (bench_qp), qp_synthetic (bench_qp --synthetic), sim (bench_sim),
#       scene (bench_scene), render (bench_render), sweep (bench_sweep.sh),
#       sweep_arm (bench_sweep.sh ... arm), sweep_three_paddles, sweep_three_links
#       (bench_sweep.sh ... three_paddles|three_links), video (bench_video.sh),
#       build_clean (bench_build.sh: clean builds in temporary folders of its own;
#       `bench/run.sh build_clean build DIR` keeps them in DIR).
# BUILD_DIR (default build) must hold the benchmarks
# (-DLIMBMPC_BUILD_BENCHMARKS=ON; scripts/test.sh's build/ has them) for the
# C++ ones. ARGS go to the benchmark. LIMBMPC_BENCH_DIR overrides results/bench.
# Timings move with the machine's load: run on a quiet machine, and read the
# load lines before comparing two files.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
name=${1:?usage: bench/run.sh NAME [BUILD_DIR] [ARGS...]}
build=${2:-build}
shift $(($# < 2 ? $# : 2))

case $name in
  qp) cmd=("$build/bench/bench_qp" "$@") ;;
  qp_synthetic) cmd=("$build/bench/bench_qp" --synthetic "$@") ;;
  sim) cmd=("$build/bench/bench_sim" "$@") ;;
  scene) cmd=("$build/bench/bench_scene" "$@") ;;
  render) cmd=("$build/bench/bench_render" "$@") ;;
  sweep) cmd=(bash bench/bench_sweep.sh "$build" "$@") ;;
  sweep_arm) cmd=(bash bench/bench_sweep.sh "$build" arm "$@") ;;
  sweep_three_paddles) cmd=(bash bench/bench_sweep.sh "$build" three_paddles "$@") ;;
  sweep_three_links) cmd=(bash bench/bench_sweep.sh "$build" three_links "$@") ;;
  video) cmd=(bash bench/bench_video.sh "$build" "$@") ;;
  build_clean)
    [ "$build" = build ] || { echo "bench/run.sh: build_clean builds into its own folders (BUILD_DIR must be build; a folder for them after it)" >&2; exit 2; }
    cmd=(bash bench/bench_build.sh "$@") ;;
  *) echo "bench/run.sh: unknown benchmark '$name' (qp, qp_synthetic, sim, scene, render, sweep, sweep_arm, sweep_three_paddles, sweep_three_links, video, build_clean)" >&2; exit 2 ;;
esac
[ -x "${cmd[0]}" ] || [ "${cmd[0]}" = bash ] || {
  echo "bench/run.sh: ${cmd[0]} is not built (configure $build with -DLIMBMPC_BUILD_BENCHMARKS=ON)" >&2
  exit 2
}

out_dir=${LIMBMPC_BENCH_DIR:-results/bench}
mkdir -p "$out_dir"
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$( [ -n "$(git status --porcelain --untracked-files=no 2>/dev/null)" ] && echo ", dirty tree" || true)
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
mem=$(awk '/^MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)
load() { cut -d' ' -f1-3 /proc/loadavg; }

log=$(mktemp); trap 'rm -f "$log"' EXIT
load_before=$(load)
start=$(date -u +%Y-%m-%dT%H:%M:%SZ)
status=0
"${cmd[@]}" > "$log" 2>&1 || status=$?
load_after=$(load)

tmp="$out_dir/.$name.md.tmp-$(hostname)-$$"
{
  echo "# Benchmark: $name"
  echo
  echo "Written by \`bench/run.sh $name\`; the table is the benchmark's own output, verbatim."
  echo
  echo "- command: \`${cmd[*]}\`"
  echo "- commit: $commit$dirty"
  echo "- machine: $(nproc) cores ($cpu), $mem, $(uname -sr)"
  echo "- load average (1, 5, 15 min): $load_before before, $load_after after"
  echo "- started: $start"
  echo
  echo '```'
  cat "$log"
  echo '```'
} > "$tmp"
if [ "$status" -ne 0 ]; then  # a failed run leaves the last good table in place
  cat "$tmp"
  rm -f "$tmp"
  echo "bench/run.sh: $name failed (exit status $status); $out_dir/$name.md not written" >&2
  exit "$status"
fi
mv "$tmp" "$out_dir/$name.md"
echo "bench/run.sh: wrote $out_dir/$name.md" >&2
cat "$out_dir/$name.md"
