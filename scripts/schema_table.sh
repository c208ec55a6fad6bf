#!/usr/bin/env bash
# configs/README.md's two key tables are `limbmpc schema`'s output, each
# between its markers: the config's keys (--keys) and the controllers'
# options (--controllers). Checks them (exit 1 and a diff when a committed
# table is stale; ctest Schema.TheReadmesTableIsTheGeneratedOne), or with
# --write replaces them.
#   scripts/schema_table.sh LIMBMPC_BINARY [--write]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=$1
readme=configs/README.md
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cp "$readme" "$T/readme"
for table in keys controllers; do
  begin="<!-- begin: limbmpc schema --$table (scripts/schema_table.sh --write) -->"
  end="<!-- end: limbmpc schema --$table -->"
  "$bin" schema "--$table" > "$T/table"
  grep -qxF -- "$begin" "$T/readme" && grep -qxF -- "$end" "$T/readme" ||
    { echo "$readme lacks the markers of the --$table table" >&2; exit 1; }
  awk -v b="$begin" -v e="$end" -v t="$T/table" '
    $0 == b { print; while ((getline line < t) > 0) print line; skip = 1; next }
    $0 == e { skip = 0 }
    !skip { print }' "$T/readme" > "$T/next"
  mv "$T/next" "$T/readme"
done
if [ "${2:-}" = --write ]; then
  cp "$T/readme" "$readme"
elif ! diff -u "$readme" "$T/readme"; then
  echo "$readme's tables are stale: run scripts/schema_table.sh $bin --write" >&2
  exit 1
fi
