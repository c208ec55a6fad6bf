#!/usr/bin/env bash
# Builds the libFuzzer targets (clang; ASan + UBSan on our code, Debian's
# gcc-built libraries as they are) into build-fuzz/ and fuzzes each target in
# turn, one process at a time, under nice -n 19.
#
#   scripts/fuzz.sh [--merge] [SECONDS_PER_TARGET] [TARGET...]
#
# SECONDS_PER_TARGET is wall time (default 60); TARGET is config, sweep or qp
# (default: all three). Seeds are the shipped configs, the broken configs of
# tests/experiment/invalid_configs/, configs/qp/, tests/fuzz/seeds/<target>/
# and the committed corpus tests/fuzz/corpus/<target>/. New inputs go to
# build-fuzz/work/<target>/corpus/, crashes to build-fuzz/work/<target>/crashes/.
# A crash stops that target; the others still run, and the exit status is 1.
# --merge then minimises everything (libFuzzer -merge=1) into
# tests/fuzz/corpus/<target>/, ready to commit.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

merge=0
if [ "${1:-}" = "--merge" ]; then merge=1; shift; fi
seconds=${1:-60}
case $seconds in
  '' | *[!0-9]*) echo "fuzz.sh: SECONDS_PER_TARGET must be a whole number, got '$seconds'" >&2; exit 2 ;;
esac
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(config sweep qp)

limbmpc_ensure_packages "${LIMBMPC_BUILD_PACKAGES[@]}" "${LIMBMPC_FUZZ_PACKAGES[@]}"

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$PWD
  export CCACHE_SLOPPINESS=pch_defines,time_macros  # what ccache needs with the precompiled headers
fi
nice -n 19 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DLIMBMPC_FUZZ=ON -DLIMBMPC_BUILD_TESTS=OFF -DLIMBMPC_BUILD_BENCHMARKS=OFF -DLIMBMPC_BUILD_STUDY=OFF "${launcher[@]}" >/dev/null
nice -n 19 cmake --build build-fuzz -j"${LIMBMPC_JOBS:-$(nproc)}" --target "${targets[@]/#/fuzz_}"

# A sanitizer report is a crash: stop at the first, with a symbolised stack.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

seeds_of() {
  case $1 in
    config) echo configs/*.yaml tests/experiment/invalid_configs/*.yaml tests/fuzz/seeds/config/* ;;
    sweep) echo configs/*.yaml tests/experiment/invalid_configs/*.yaml tests/fuzz/seeds/sweep/* tests/fuzz/seeds/config/* ;;
    qp) echo configs/qp/*.yaml tests/fuzz/seeds/qp/* ;;
    *) echo "unknown target $1" >&2; return 1 ;;
  esac
}
dict_of() { [ "$1" = qp ] && echo tests/fuzz/qp.dict || echo tests/fuzz/config.dict; }

status=0
summary=()
for t in "${targets[@]}"; do
  work=build-fuzz/work/$t
  rm -rf "$work/seeds"
  mkdir -p "$work/seeds" "$work/corpus" "$work/crashes" "tests/fuzz/corpus/$t"
  # shellcheck disable=SC2046
  cp $(seeds_of "$t") "$work/seeds/"
  # -timeout: a sweep of the largest allowed size (100000 trials) expands in
  # about 40 s under ASan; anything slower is a hang.
  opts=(-timeout=60 -rss_limit_mb=2048 -max_len=8192 -dict="$(dict_of "$t")")
  echo "fuzzing $t for ${seconds} s (log: $work/fuzz.log)" >&2
  rc=0
  /usr/bin/time -f '%U %S' -o "$work/cpu.txt" nice -n 19 "build-fuzz/fuzz/fuzz_$t" "${opts[@]}" \
    -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/crashes/" \
    "$work/corpus" "tests/fuzz/corpus/$t" "$work/seeds" >"$work/fuzz.log" 2>&1 || rc=$?
  cpu=$(tail -1 "$work/cpu.txt" | awk '{printf "%.0f", $1 + $2}')
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/fuzz.log" | tail -1)
  # No coverage line when a seed fails at once; grep's status must not end the script.
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$work/fuzz.log" | tail -1 || true)
  line="$t: ${cpu} CPU-s, ${execs:-?} execs, ${cov:-no coverage line}"
  if [ "$rc" -ne 0 ]; then
    status=1
    line+=", STOPPED (exit $rc): $(grep -m1 -E 'ERROR: |violation|runtime error|Test unit written' "$work/fuzz.log" || true)"
    line+=" -> $(ls -t "$work/crashes" | head -1)"
  fi
  summary+=("$line")
  if [ "$merge" -eq 1 ]; then
    merged=$(mktemp -d build-fuzz/work/merged-XXXXXX)
    nice -n 19 "build-fuzz/fuzz/fuzz_$t" "${opts[@]}" -merge=1 "$merged" "tests/fuzz/corpus/$t" "$work/corpus" \
      "$work/seeds" >"$work/merge.log" 2>&1
    rm -rf "tests/fuzz/corpus/$t"
    mv "$merged" "tests/fuzz/corpus/$t"
    summary+=("  $t corpus minimised to $(ls "tests/fuzz/corpus/$t" | wc -l) files in tests/fuzz/corpus/$t")
  fi
done
printf '%s\n' "${summary[@]}"
exit $status
