#!/usr/bin/env bash
# Installs what is missing, builds limbmpc and runs the whole ctest suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_ensure_packages "${LIMBMPC_BUILD_PACKAGES[@]}" "${LIMBMPC_TEST_PACKAGES[@]}"
limbmpc_build build
ctest --test-dir build --output-on-failure -j"$(nproc)"
