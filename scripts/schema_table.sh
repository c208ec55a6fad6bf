#!/usr/bin/env bash
# configs/README.md's table of controller options is `limbmpc schema`'s
# output, between the markers below. Checks it (exit 1 and a diff when the
# committed table is stale; ctest Schema.TheReadmesTableIsTheGeneratedOne),
# or with --write replaces it.
#   scripts/schema_table.sh LIMBMPC_BINARY [--write]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=$1
readme=configs/README.md
begin='<!-- begin: limbmpc schema (scripts/schema_table.sh --write) -->'
end='<!-- end: limbmpc schema -->'
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
"$bin" schema > "$T/table"
grep -qxF "$begin" "$readme" && grep -qxF "$end" "$readme" || { echo "$readme lacks the schema markers" >&2; exit 1; }
awk -v b="$begin" -v e="$end" -v t="$T/table" '
  $0 == b { print; while ((getline line < t) > 0) print line; skip = 1; next }
  $0 == e { skip = 0 }
  !skip { print }' "$readme" > "$T/readme"
if [ "${2:-}" = --write ]; then
  cp "$T/readme" "$readme"
elif ! diff -u "$readme" "$T/readme"; then
  echo "$readme's table is stale: run scripts/schema_table.sh $bin --write" >&2
  exit 1
fi
