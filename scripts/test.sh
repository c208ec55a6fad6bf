#!/usr/bin/env bash
# Installs what is missing, builds everything (limbmpc, the tests, the
# benchmarks and the study programs), runs the whole ctest suite, then
# checks that the paper study still gives the committed results/paper
# (scripts/check_results.sh paper, about 40 s), and that every study's report
# is the one its committed files give (scripts/check_reports.sh, seconds).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_ensure_packages "${LIMBMPC_BUILD_PACKAGES[@]}" "${LIMBMPC_RENDER_PACKAGES[@]}" \
  "${LIMBMPC_VIEWER_PACKAGES[@]}" "${LIMBMPC_PYTHON_PACKAGES[@]}" "${LIMBMPC_TEST_PACKAGES[@]}" "${LIMBMPC_PLOT_PACKAGES[@]}"
limbmpc_build build
ctest --test-dir build --output-on-failure -j"$(nproc)"
scripts/check_results.sh paper
scripts/check_reports.sh  # every results/<study>/README.md is the one its committed files give (seconds)
