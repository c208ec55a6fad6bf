#!/usr/bin/env bash
# `limbmpc view` in a real window: under Xvfb when it is installed (GLFW gets
# a GLX context from Mesa's llvmpipe), else on $DISPLAY. Exits 77 (ctest:
# skipped) when there is neither. Without any display it must fail cleanly.
#   test_view.sh LIMBMPC TRIAL_DIR
set -euo pipefail
limbmpc=$1 trial=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# No display at all: a clear error, exit 1, before any window. (A limbmpc
# configured without GLFW has no window to test, and says so.)
if env -u DISPLAY -u WAYLAND_DISPLAY "$limbmpc" view "$trial" --quit-after 0 2>"$tmp/err"; then
  echo "FAIL: view without a display succeeded" >&2; exit 1
else
  rc=$?
  if grep -q "built without GLFW" "$tmp/err"; then
    echo "SKIP: this limbmpc was built without GLFW (Debian: apt-get install libglfw3-dev, then rebuild)"
    exit 77
  fi
  [ "$rc" -eq 1 ] || { echo "FAIL: view without a display exited $rc, not 1" >&2; cat "$tmp/err" >&2; exit 1; }
  grep -q "display" "$tmp/err" || { echo "FAIL: no word about the display:" >&2; cat "$tmp/err" >&2; exit 1; }
fi
# Not a trial: bad input, whatever the display.
mkdir "$tmp/empty"
set +e; "$limbmpc" view "$tmp/empty" 2>/dev/null; rc=$?; set -e
[ "$rc" -eq 2 ] || { echo "FAIL: view of a non-trial exited $rc, not 2" >&2; exit 1; }

if command -v xvfb-run >/dev/null && command -v xauth >/dev/null; then
  run=(xvfb-run -a -s "-screen 0 1024x768x24")
elif [ -n "${DISPLAY:-}" ]; then
  run=()
else
  echo "SKIP: no display and no Xvfb (Debian: apt-get install xvfb xauth)"
  exit 77
fi
"${run[@]}" "$limbmpc" view "$trial" --speed 4 --quit-after 2 --width 640 --height 360 \
  --screenshot "$tmp/shot.png" 2>"$tmp/err" || { echo "FAIL: view exited $?" >&2; cat "$tmp/err" >&2; exit 1; }
grep -q "matches its steps.csv" "$tmp/err"
# A 640 x 360 PNG (IHDR at bytes 16-23) with something drawn: a blank one
# compresses to a few hundred bytes.
[ "$(od -An -tx1 -j16 -N8 "$tmp/shot.png" | tr -d ' \n')" = "0000028000000168" ] ||
  { echo "FAIL: the screenshot is not 640 x 360" >&2; exit 1; }
size=$(stat -c %s "$tmp/shot.png")
[ "$size" -gt 20000 ] || { echo "FAIL: the screenshot looks blank ($size bytes)" >&2; exit 1; }
echo "ok: view played under ${run[0]:-\$DISPLAY} and drew a ${size}-byte 640x360 frame"
