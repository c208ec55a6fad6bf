#!/usr/bin/env bash
# Builds the whole project and its ctest suite with gcc's AddressSanitizer and
# UndefinedBehaviorSanitizer (-DLIMBMPC_SANITIZE=ON) into build-asan/ and runs
# the whole suite there, under nice -n 19.
#
#   scripts/sanitize.sh [CTEST_ARGS...]     e.g. scripts/sanitize.sh -R Sweep
#
# Only our code (and header-only Eigen, nlohmann::json) is instrumented;
# Debian's libraries are linked as they are. Tests that cannot run under ASan
# are registered as skipped with their reason (tests/CMakeLists.txt).
# Leak checking is on where LeakSanitizer works (it needs ptrace-like
# access, which some containers deny); the script says which.
# tests/sanitizers/lsan.supp holds the leak suppressions, each with its reason.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_ensure_packages "${LIMBMPC_BUILD_PACKAGES[@]}" "${LIMBMPC_RENDER_PACKAGES[@]}" "${LIMBMPC_VIEWER_PACKAGES[@]}" \
  "${LIMBMPC_TEST_PACKAGES[@]}"

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$PWD
  export CCACHE_SLOPPINESS=pch_defines,time_macros  # what ccache needs with the precompiled headers
fi
# -O1 keeps the suite's 10,000-QP tests quick while keeping stacks readable;
# no NDEBUG, so Eigen's and our asserts are checked too.
nice -n 19 cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DLIMBMPC_SANITIZE=ON -DLIMBMPC_BUILD_BENCHMARKS=OFF -DLIMBMPC_BUILD_STUDY=OFF "${launcher[@]}" >/dev/null

# Does LeakSanitizer work here?
probe=build-asan/lsan_probe
# The pointer is overwritten, not left in a stale stack slot that LSan would scan.
printf '#include <cstdlib>\nvoid* volatile lost;\nint main() { lost = std::malloc(64); lost = nullptr; }\n' > "$probe.cpp"
g++ -fsanitize=address -g "$probe.cpp" -o "$probe"
probe_out=$(ASAN_OPTIONS=detect_leaks=1 "$probe" 2>&1 || true)  # exits 1 when it reports the leak
if grep -q "detected memory leaks" <<<"$probe_out"; then
  leaks=1
  echo "LeakSanitizer works here: detect_leaks=1" >&2
else
  leaks=0
  echo "LeakSanitizer does not work here (ptrace denied?): detect_leaks=0" >&2
fi

# Mesa's EGL loads its gallium driver (swrast_dri.so, llvmpipe) with dlopen
# and unloads it at exit; what the driver's globals still pointed to then
# looks leaked ("<unknown module>", 112 bytes in every rendering test).
# Preloaded, the driver stays mapped and LeakSanitizer sees those pointers.
# ASan must otherwise come first in the library list: verify_asan_link_order=0.
# Only ctest's processes get it (not the compilers).
dri=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
link_order=""
preload=()
if [ "$leaks" = 1 ] && [ -f "$dri" ]; then
  preload=(env "LD_PRELOAD=$dri${LD_PRELOAD:+:$LD_PRELOAD}")
  link_order=":verify_asan_link_order=0"
  echo "ctest preloads $dri so that its globals stay visible to LeakSanitizer" >&2
fi
export ASAN_OPTIONS="detect_leaks=$leaks:halt_on_error=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1$link_order"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# Building runs each gtest binary to list its tests, so the options are set first.
start=$(date +%s)
nice -n 19 cmake --build build-asan -j"${LIMBMPC_JOBS:-$(nproc)}"
built=$(date +%s)
rc=0
nice -n 19 "${preload[@]}" ctest --test-dir build-asan --output-on-failure -j"${LIMBMPC_JOBS:-$(nproc)}" "$@" || rc=$?
echo "sanitize.sh: build $((built - start)) s, ctest $(($(date +%s) - built)) s, ctest exit $rc" >&2
exit $rc
