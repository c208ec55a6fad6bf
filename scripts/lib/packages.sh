# Debian bookworm packages limbmpc needs, and a helper that installs the
# missing ones (apt-get; sudo when not root). Sourced by the set-up scripts.

# Each set-up script installs what it builds and runs, no more:
#   studies (reproduce.sh, goal_map.sh, ...): BUILD RENDER PLOT, build/limbmpc only
#     (python_baseline.sh adds PYTHON and the Python module)
#   test.sh: BUILD RENDER VIEWER PYTHON TEST PLOT, everything (then
#     scripts/check_results.sh paper and scripts/check_reports.sh)
# Build limbmpc (the command and its off-screen renderer; the viewer when
# VIEWER's GLFW is installed). Ninja is the
# generator (limbmpc_configure), so no make; no find_package of this build or
# of its libraries' CMake files uses pkg-config. git records the commit.
LIMBMPC_BUILD_PACKAGES=(
  cmake ninja-build g++ git
  libmujoco-dev libqhull-dev          # MuJoCo 2.2.2; its CMake config names qhull's headers
  libeigen3-dev libnlopt-cxx-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libpng-dev libegl-dev libgl-dev     # off-screen rendering (limbmpc render, filmstrip, video)
)
# limbmpc view's window (GLFW, linked into limbmpc when it is installed):
# for scripts/test.sh, which tests it; the studies open no window.
LIMBMPC_VIEWER_PACKAGES=(libglfw3-dev)
# The Python module (import limbmpc), for /usr/bin/python3: scripts/test.sh
# and scripts/python_baseline.sh.
LIMBMPC_PYTHON_PACKAGES=(pybind11-dev python3-dev python3-numpy)
# What limbmpc render and filmstrip run on: Mesa's EGL and its software renderer.
LIMBMPC_RENDER_PACKAGES=(libegl-mesa0 libgl1-mesa-dri)
# The ctest suite: GoogleTest; ffmpeg for limbmpc video's tests (H.264,
# run as a child process); the Slurm integration test, the GNU Parallel
# recipe, and limbmpc view's test under a virtual X server (xvfb-run needs
# xauth, only recommended).
# The Python module's tests (pytest, pandas for run_sweep's tables) and its
# notebook run top to bottom (jupyter nbconvert, the python3 kernel).
LIMBMPC_TEST_PACKAGES=(libgtest-dev libgmock-dev ffmpeg slurmctld slurmd slurm-client munge parallel xvfb xauth
  python3-pytest python3-pandas jupyter-nbconvert python3-ipykernel)
# scripts/fuzz.sh: clang's libFuzzer and sanitizer runtimes, llvm-symbolizer for the stacks,
# /usr/bin/time for each target's CPU time.
LIMBMPC_FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev llvm-14 time)
# Plots of the studies (scripts/*.py, run with /usr/bin/python3).
LIMBMPC_PLOT_PACKAGES=(python3 python3-matplotlib python3-numpy)

limbmpc_missing_packages() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}

limbmpc_ensure_packages() {
  local missing
  missing=$(limbmpc_missing_packages "$@")
  [ -z "$missing" ] && return 0
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "need root or sudo to install: $missing" >&2; return 1; }
    sudo="sudo"
  fi
  echo "installing: $missing" >&2
  # shellcheck disable=SC2086
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  # shellcheck disable=SC2086
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
}

# Configures $1 (default build/) for Release: with Ninja when it is there,
# ccache when it is there (CMakeLists.txt). Further arguments (-D...) are
# given to a new folder; an existing one keeps its generator and options.
limbmpc_configure() {
  local dir=${1:-build}
  [ $# -gt 0 ] && shift
  if [ -f "$dir/CMakeCache.txt" ]; then
    cmake -S . -B "$dir"
    return
  fi
  local generator=()
  command -v ninja > /dev/null && generator=(-G Ninja)
  cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
}

# Configure and build everything into $1 (default build/) with every core:
# limbmpc, the tests, the benchmarks and the study programs.
limbmpc_build() {
  local dir=${1:-build}
  local all=(-DLIMBMPC_BUILD_TESTS=ON -DLIMBMPC_BUILD_BENCHMARKS=ON -DLIMBMPC_BUILD_STUDY=ON -DLIMBMPC_BUILD_PYTHON=ON)
  limbmpc_configure "$dir" "${all[@]}"
  cmake -S . -B "$dir" "${all[@]}" > /dev/null  # a folder a study configured gets them too
  cmake --build "$dir" -j"$(nproc)"
}

# Where the studies write their folders: $LIMBMPC_RESULTS_DIR, else results/
# (scripts/check_results.sh runs them into a scratch folder).
limbmpc_results_dir() {
  echo "${LIMBMPC_RESULTS_DIR:-results}"
}

# The start of a study script: what it needs to build, render and plot, and
# build/limbmpc (only that target; a new build/ is configured without the
# tests, benchmarks and study programs: their GoogleTest is not installed).
limbmpc_study_setup() {
  limbmpc_ensure_packages "${LIMBMPC_BUILD_PACKAGES[@]}" "${LIMBMPC_RENDER_PACKAGES[@]}" "${LIMBMPC_PLOT_PACKAGES[@]}"
  limbmpc_configure build -DLIMBMPC_BUILD_TESTS=OFF -DLIMBMPC_BUILD_BENCHMARKS=OFF -DLIMBMPC_BUILD_STUDY=OFF \
    -DLIMBMPC_BUILD_PYTHON=OFF
  cmake --build build -j"$(nproc)" --target limbmpc
}

# Writes FILE: "WHAT: SECONDS s wall on N cores (time, commit)", the
# machine-dependent figure a study keeps apart from its tables.
limbmpc_write_wall_time() {
  local file=$1 what=$2 seconds=$3
  echo "$what: $seconds s wall on $(nproc) cores ($(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown))" \
    > "$file"
}
