#!/usr/bin/env bash
# Clean build times on this machine, as the set-up scripts build: a new
# build folder configured by scripts/lib/packages.sh's limbmpc_configure
# (Ninja when present, Release), the compiler cache off (CCACHE_DISABLE=1):
#   1. what scripts/reproduce.sh builds: the `limbmpc` target, with the
#      tests, benchmarks, study programs and Python module off (the viewer is
#      in it here: this machine has test.sh's GLFW);
#   2. what scripts/test.sh builds: everything (limbmpc, the Python module,
#      the tests, the benchmarks, the study programs).
# Each from an empty folder, timed (wall, and the CPU of every compiler and
# linker). Needs the packages scripts/test.sh installs. Run it on a quiet
# machine, through bench/run.sh build_clean (which writes
# results/bench/build_clean.md).
#   bench/bench_build.sh [SCRATCH_DIR]   (default: a temporary folder, removed)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh
if [ $# -gt 0 ]; then scratch=$1; keep=1; else scratch=$(mktemp -d -t limbmpc-build.XXXXXX); keep=0; fi
mkdir -p "$scratch"
[ "$keep" -eq 1 ] || trap 'rm -rf "$scratch"' EXIT

# timed NAME DIR TARGET CMAKE_ARGS...: a clean configure and build of TARGET into DIR.
timed() {
  local name=$1 dir=$2 target=$3; shift 3
  rm -rf "$dir"
  local t0 t1
  t0=$(date +%s.%N)
  if ! ( export CCACHE_DISABLE=1 TIMEFORMAT='%U %S'
         { time { limbmpc_configure "$dir" "$@" && cmake --build "$dir" -j"$(nproc)" --target "$target"; } > "$dir.log" 2>&1; } 2> "$dir.cpu" ); then
    echo "bench_build: the $name build failed; the end of its log:" >&2
    tail -n 40 "$dir.log" >&2
    exit 1
  fi
  t1=$(date +%s.%N)
  awk -v name="$name" -v wall="$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')" \
    '{printf "| %s | %.0f s | %.0f s |\n", name, wall, $1 + $2}' "$dir.cpu"
  rm -rf "$dir"
}

echo "| clean build (configure + build, -j$(nproc)) | wall | CPU (user + sys) |"
echo "|---|---|---|"
timed "\`limbmpc\` (scripts/reproduce.sh's build)" "$scratch/limbmpc" limbmpc \
  -DLIMBMPC_BUILD_TESTS=OFF -DLIMBMPC_BUILD_BENCHMARKS=OFF -DLIMBMPC_BUILD_STUDY=OFF -DLIMBMPC_BUILD_PYTHON=OFF
timed "everything (scripts/test.sh's build)" "$scratch/all" all \
  -DLIMBMPC_BUILD_TESTS=ON -DLIMBMPC_BUILD_BENCHMARKS=ON -DLIMBMPC_BUILD_STUDY=ON
echo
echo "Target (issue \"A newcomer's first hour\"): a clean build of everything in <= 5 min on 2 cores."
