#!/usr/bin/env bash
# `cellmap run --cache DIR` through the real runner on the demo's mesh pipeline: the first run fills the cache;
# a second run of the unchanged graph runs no node and leaves every output byte-identical; a run into a new
# folder takes every value from the cache and writes the same bytes; a truncated entry and a corrupt one are
# each a miss with a warning naming the file, and the outputs stay the same bytes; an edit re-runs only what it feeds.
#   disk_cache.sh CELLMAP SOURCE_DIR
set -euo pipefail
cellmap=$1
src=$2
work=$(mktemp -d /tmp/cellmap-cache-XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$src/graphs" "$work/graphs"
"$cellmap" -q run "$src/graphs/simulate_cell.yaml" --set frames=10 --out "$work/cell" >/dev/null
graph="$work/graphs/cell_mesh.yaml"
run() {  # run OUT [--set ...]: stderr kept in $work/err
  local out=$1
  shift
  "$cellmap" run "$graph" --set "mesh=$work/cell/spatial_mesh.obj" --cache "$work/cache" --out "$out" "$@" \
    >/dev/null 2>"$work/err" || { cat "$work/err"; echo "FAIL: the run into $out failed"; exit 1; }
}
# Nodes of the last run's report that ran, as "id" lines, and how many came from the cache.
report() { node -e "const r = JSON.parse(require('fs').readFileSync(process.argv[1], 'utf8')); $2" "$1/run-report.json"; }
ran() { report "$1" 'for (const n of r.nodes) if (n.ran && !n.cached) console.log(n.id)'; }
cached() { report "$1" 'console.log(r.nodes.filter((n) => n.cached).length)'; }
# Every output's checksum but the report's (it holds timings).
sums() { (cd "$1" && find . -type f ! -name run-report.json | sort | xargs sha256sum); }
fail() { echo "FAIL: $*"; exit 1; }

run "$work/a"
nodes=$(ran "$work/a" | wc -l)
[ "$(cached "$work/a")" = 0 ] || fail "the first run took values from an empty cache"
entries=$(find "$work/cache" -name '*.entry' | wc -l)
echo "first run: $nodes nodes ran, $entries cache entries"
first=$(sums "$work/a")

run "$work/a"
[ -z "$(ran "$work/a")" ] || fail "the second run of the unchanged graph ran: $(ran "$work/a" | tr '\n' ' ')"
[ "$(sums "$work/a")" = "$first" ] || fail "the second run changed an output"
echo "second run: $(cached "$work/a") of $nodes nodes from the cache, outputs byte-identical"

# Another process, another folder: the writers have no files there, so they write them from cached values.
run "$work/b"
again=$(ran "$work/b" | tr '\n' ' ')
[ "$(sums "$work/b")" = "$first" ] || fail "a run into a new folder from the cache wrote other bytes"
echo "new folder: ran only ${again:-nothing}; outputs byte-identical"

# Damage the two largest entries: one cut in half, one with a byte changed in its middle.
mapfile -t big < <(find "$work/cache" -name '*.entry' -printf '%s %p\n' | sort -rn | head -2 | cut -d' ' -f2)
size=$(stat -c %s "${big[0]}")
truncate -s $((size / 2)) "${big[0]}"
size=$(stat -c %s "${big[1]}")
printf '\xff' | dd of="${big[1]}" bs=1 seek=$((size / 2)) conv=notrunc status=none
rm -rf "$work/a"
run "$work/a"
grep -q "cache: ${big[0]}: truncated; the node runs again" "$work/err" || { cat "$work/err"; fail "no warning for the truncated entry"; }
grep -q "cache: ${big[1]}: checksum mismatch; the node runs again" "$work/err" || { cat "$work/err"; fail "no warning for the corrupt entry"; }
[ "$(sums "$work/a")" = "$first" ] || fail "a run over damaged entries wrote other bytes"
echo "damaged entries: two warnings, ran $(ran "$work/a" | wc -l) nodes, outputs byte-identical"

# An edit: only what the edits file feeds runs again.
printf 'frame: base_link\nedits:\n  - {op: add, at: [0.325, -0.475, 0.925]}\n' >"$work/graphs/cells/demo_edits.yaml"
run "$work/a"
edited=$(ran "$work/a" | tr '\n' ' ')
grep -q "workspace/finish/edit " <<<"$edited " || fail "the edit did not re-run workspace/finish/edit: $edited"
grep -q "sample\|clean/" <<<"$edited" && fail "the edit re-ran the mapping: $edited"
echo "after an edit: ran $edited"
echo "PASS"
