#!/usr/bin/env bash
# The editor's browser tests: simulates the demo cell (unless CELLMAP_TEST_CELL names one), then runs
# editor.test.mjs with node's test runner. Usage: run.sh [CELLMAP]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
export CELLMAP=$(realpath "${1:-$root/build/bin/cellmap}")
# Whatever the tests, the browser and the servers put in a temporary folder goes in this one, removed at the end
# unless a test failed.
scratch=$(mktemp -d "${TMPDIR:-/tmp}/cellmap-browser.XXXXXX")
trap 'rc=$?; if [ $rc = 0 ]; then rm -rf "$scratch"; else echo "run.sh: kept $scratch for the failure" >&2; fi' EXIT
# The picture test 22 takes, where it was asked for (a relative path from where run.sh was started).
export CELLMAP_EDITOR_PNG=$(realpath -m "${CELLMAP_EDITOR_PNG:-${TMPDIR:-/tmp}/cellmap-editor.png}")
export TMPDIR=$scratch
if [ -z "${CELLMAP_TEST_CELL:-}" ]; then
  "$CELLMAP" -q run "$root/graphs/simulate_cell.yaml" --set frames=90 --out "$scratch/cell" >/dev/null
  export CELLMAP_TEST_CELL=$scratch/cell
fi
cd "$here"
node --test --test-concurrency=1 editor.test.mjs live.test.mjs mount.test.mjs
