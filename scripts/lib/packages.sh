# Debian bookworm packages limbmpc needs, and a helper that installs the
# missing ones (apt-get; sudo when not root). Sourced by the set-up scripts.

# Build, test and run.
LIMBMPC_BUILD_PACKAGES=(
  cmake make g++ git pkg-config
  libmujoco-dev libqhull-dev          # MuJoCo 2.2.2; its CMake config names qhull's headers
  libeigen3-dev libnlopt-cxx-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev
  libpng-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri   # off-screen rendering
  libglfw3-dev                        # limbmpc view's window
  ffmpeg                              # limbmpc video's H.264 encoder (run as a child process)
)
# The Slurm integration test, the GNU Parallel recipe, and limbmpc view's
# test under a virtual X server (xvfb-run needs xauth, only recommended).
LIMBMPC_TEST_PACKAGES=(slurmctld slurmd slurm-client munge parallel xvfb xauth)
# scripts/fuzz.sh: clang's libFuzzer and sanitizer runtimes, llvm-symbolizer for the stacks,
# /usr/bin/time for each target's CPU time.
LIMBMPC_FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev llvm-14 time)
# Plots of the paper reproduction.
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

# Configure and build into $1 (default build/) with every core.
limbmpc_build() {
  local dir=${1:-build}
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$dir" -j"$(nproc)"
}

# Where the studies write their folders: $LIMBMPC_RESULTS_DIR, else results/
# (scripts/check_results.sh runs them into a scratch folder).
limbmpc_results_dir() {
  echo "${LIMBMPC_RESULTS_DIR:-results}"
}

# The start of a study script: what it needs to build and plot, and a build.
limbmpc_study_setup() {
  limbmpc_ensure_packages "${LIMBMPC_BUILD_PACKAGES[@]}" "${LIMBMPC_PLOT_PACKAGES[@]}"
  limbmpc_build build
}

# Writes FILE: "WHAT: SECONDS s wall on N cores (time, commit)", the
# machine-dependent figure a study keeps apart from its tables.
limbmpc_write_wall_time() {
  local file=$1 what=$2 seconds=$3
  echo "$what: $seconds s wall on $(nproc) cores ($(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown))" \
    > "$file"
}
