#!/usr/bin/env bash
# The editor's browser tests: simulates the demo cell (unless CELLMAP_TEST_CELL names one), then runs
# editor.test.mjs with node's test runner. Usage: run.sh [CELLMAP]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
export CELLMAP=$(realpath "${1:-$root/build/bin/cellmap}")
if [ -z "${CELLMAP_TEST_CELL:-}" ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  "$CELLMAP" -q run "$root/graphs/simulate_cell.yaml" --set frames=90 --out "$tmp/cell" >/dev/null
  export CELLMAP_TEST_CELL=$tmp/cell
fi
cd "$here"
node --test --test-concurrency=1 editor.test.mjs live.test.mjs mount.test.mjs
