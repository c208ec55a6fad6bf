#!/usr/bin/env bash
# Set-up times, as a newcomer meets them: a clean clone of this repository's
# HEAD, then scripts/reproduce.sh in it (installs what is missing, builds
# build/limbmpc, runs the paper's two studies), then scripts/test.sh in the
# same clone (installs the test packages, builds everything, ctest,
# scripts/check_results.sh paper, scripts/check_reports.sh). Each is timed
# (wall, and the CPU of all its children) and the table written to
# results/bench/setup.md with the machine, its load, the commit and which
# Debian packages were missing before (on a machine that has them all, the
# apt-get part of a fresh machine's set-up is not in these times).
# The compiler cache is off (CCACHE_DISABLE=1): a fresh machine has an empty
# one. Takes 10 minutes or more of every core; run it on a quiet machine.
#   bench/bench_setup.sh [SCRATCH_DIR]     (LIMBMPC_BENCH_DIR overrides results/bench)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"
source scripts/lib/packages.sh
scratch=${1:-$(mktemp -d -t limbmpc-setup.XXXXXX)}
mkdir -p "$scratch"
clone=$scratch/limbmpc
rm -rf "$clone"
out_dir=${LIMBMPC_BENCH_DIR:-$repo/results/bench}
mkdir -p "$out_dir"

commit=$(git rev-parse --short HEAD)
dirty=$( [ -n "$(git status --porcelain --untracked-files=no)" ] && echo " (the clone has HEAD; the work tree's uncommitted changes are not in it)" || true)
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
mem=$(awk '/^MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)
load() { cut -d' ' -f1-3 /proc/loadavg; }
missing_study=$(limbmpc_missing_packages "${LIMBMPC_BUILD_PACKAGES[@]}" "${LIMBMPC_RENDER_PACKAGES[@]}" "${LIMBMPC_PLOT_PACKAGES[@]}" | awk 'NF && !seen[$0]++' | xargs)
missing_test=$(limbmpc_missing_packages "${LIMBMPC_VIEWER_PACKAGES[@]}" "${LIMBMPC_PYTHON_PACKAGES[@]}" "${LIMBMPC_TEST_PACKAGES[@]}" | awk 'NF && !seen[$0]++' | xargs)

git clone --quiet --no-hardlinks "$repo" "$clone"

# run NAME CMD...: times CMD in the clone; sets NAME_wall, NAME_cpu, NAME_status, NAME_load.
run() {
  local name=$1; shift
  local t0 t1 status=0 before
  before=$(load)
  t0=$(date +%s.%N)
  ( cd "$clone" && TIMEFORMAT='%U %S' && { time CCACHE_DISABLE=1 "$@" > "$scratch/$name.log" 2>&1; } 2> "$scratch/$name.cpu" ) || status=$?
  t1=$(date +%s.%N)
  printf -v "${name}_wall" "%.0f" "$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')"
  printf -v "${name}_cpu" '%.0f' "$(awk '{print $1 + $2}' "$scratch/$name.cpu" 2>/dev/null || echo 0)"
  printf -v "${name}_status" '%s' "$status"
  printf -v "${name}_load" '%s' "$before before, $(load) after"
}

start=$(date -u +%Y-%m-%dT%H:%M:%SZ)
run reproduce scripts/reproduce.sh
run test scripts/test.sh

studies=$(sed -n 's/^studies: \([0-9]*\) s wall.*/\1/p' "$clone/results/paper/wall_time.txt" 2>/dev/null || true)
mmss() { printf '%d min %02d s' $(($1 / 60)) $(($1 % 60)); }
verdict() {  # seconds status
  [ "$2" -ne 0 ] && { echo "**failed (exit status $2)**, see the log"; return; }
  [ "$1" -le 300 ] && echo "met" || echo "**not met**"
}
tmp="$out_dir/.setup.md.tmp-$(hostname)-$$"
{
  echo "# Set-up times: scripts/reproduce.sh, then scripts/test.sh, in a clean clone"
  echo
  echo "Written by \`bench/bench_setup.sh\`: a \`git clone\` of commit $commit$dirty, each script run in it"
  echo "in turn, with the compiler cache off (\`CCACHE_DISABLE=1\`, as on a fresh machine)."
  echo
  echo "- machine: $(nproc) cores ($cpu), $mem, $(uname -sr)"
  echo "- started: $start"
  echo "- Debian packages missing before (installed by the scripts, inside their times): studies: ${missing_study:-none}; tests: ${missing_test:-none}"
  [ -z "$missing_study$missing_test" ] &&
    echo "- every package was installed already: a fresh machine adds the apt-get download and install to these times"
  echo
  echo "| script | wall | CPU (user + sys, all children) | load average before, after | target (≤ 5 min wall) |"
  echo "|---|---|---|---|---|"
  echo "| \`scripts/reproduce.sh\` | $(mmss "$reproduce_wall") | $reproduce_cpu s | $reproduce_load | $(verdict "$reproduce_wall" "$reproduce_status") |"
  echo "| \`scripts/test.sh\`, after it | $(mmss "$test_wall") | $test_cpu s | $test_load | $(verdict "$test_wall" "$test_status") |"
  echo
  [ -n "$studies" ] && echo "Of \`reproduce.sh\`'s time, the two studies took $studies s (\`results/paper/wall_time.txt\` of the clone); the rest is installing and building \`limbmpc\`."
  echo
  echo "Logs: \`$scratch/reproduce.log\`, \`$scratch/test.log\` (not kept in the repository)."
} > "$tmp"
mv "$tmp" "$out_dir/setup.md"
cat "$out_dir/setup.md"
[ "$reproduce_status" -eq 0 ] && [ "$test_status" -eq 0 ]
