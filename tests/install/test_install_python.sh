#!/usr/bin/env bash
# Installs limbmpc into a temporary prefix, moves the prefix, and checks that
# the installed Python package imports from PREFIX/lib/python3/dist-packages
# and reads PREFIX/share/limbmpc/models (broken on purpose: the error names
# it), LIMBMPC_MODELS unset throughout.
set -euo pipefail
build=$1 python=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset LIMBMPC_MODELS PYTHONPATH
cmake --install "$build" --prefix "$tmp/prefix" > /dev/null
mv "$tmp/prefix" "$tmp/moved"
export PYTHONPATH="$tmp/moved/lib/python3/dist-packages"
scene="$tmp/moved/share/limbmpc/models/supine_human.xml"
cd "$tmp"
"$python" -c "import limbmpc; print(limbmpc.model(None, q=[0.2, -0.1], world=True)['model'])" | grep -qx world
echo "<mujoco><broken" > "$scene"
if "$python" -c "import limbmpc; limbmpc.model(None, q=[0.2, -0.1], world=True)" 2> "$tmp/err"; then
  echo "the installed package did not read the installed scene" >&2
  exit 1
fi
grep -q "$scene" "$tmp/err" || { echo "error does not name the installed scene:" >&2; cat "$tmp/err" >&2; exit 1; }
echo "ok: the installed package reads $scene"
