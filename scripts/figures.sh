#!/usr/bin/env bash
# The headline images of README.md and the docs, made by limbmpc itself:
# results/figures/scene_start.png (the paper's start pose, 0.2, -0.1) and
# scene_goal1.png (Goal 1, 0.628, 0.385), each after 1 s of the paddles
# holding the leg in MuJoCo, 1280x720 (`limbmpc render`, off-screen, EGL).
# Writes results/figures/README.md with the commands and the commit.
#   scripts/figures.sh      (LIMBMPC_RESULTS_DIR overrides results/)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/lib/packages.sh

limbmpc_study_setup
out=$(limbmpc_results_dir)/figures
mkdir -p "$out"
commands=(
  "build/limbmpc render --q 0.2,-0.1 --out $out/scene_start.png"
  "build/limbmpc render --q 0.628,0.385 --out $out/scene_goal1.png"
)
# The commit, and whether the tree (less this folder, which holds the last
# images) differs from it.
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
dirty=$( [ -n "$(git status --porcelain --untracked-files=no -- . ":(exclude)$out" 2>/dev/null)" ] && echo " (dirty tree)" || true)
for c in "${commands[@]}"; do
  $c
done
{
  echo "# Headline images"
  echo
  echo "Written by \`scripts/figures.sh\` at commit $commit$dirty: the paper's start pose and Goal 1, held by"
  echo "the paddles in MuJoCo for 1 s, rendered off-screen by:"
  echo
  echo '```bash'
  printf '%s\n' "${commands[@]}"
  echo '```'
} > "$out/README.md"
cat "$out/README.md"
