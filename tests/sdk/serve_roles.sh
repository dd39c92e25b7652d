#!/usr/bin/env bash
# `cellmap serve` finds a third party's zones-file reader by its editor role, as it finds zones.read: the same
# save, sent to a graph of docs/example-plugin's example.zone_boxes and to one of the project's zones.read, over
# the same zone file, writes the same bytes; the page gets the out-of-tree node's declared figure and the re-run
# reads the saved file; two zone files in one graph are refused. Run by out_of_tree_plugin.sh with CELLMAP_PLUGIN_PATH naming the example plugin.
#   serve_roles.sh CELLMAP SOURCE_DIR WORK_DIR
set -euo pipefail
cellmap=$1
src=$2
work=$3/serve
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null || true' EXIT
fail() { echo "FAIL: $*"; exit 1; }
json() { node -e "let s = ''; process.stdin.on('data', (d) => s += d).on('end', () => { const j = JSON.parse(s); console.log($1); })"; }

# Serves graph.yaml of folder $1 until its save is answered; leaves the state and the save's reply there.
serve_and_save() {
  local dir=$1 origin=
  "$cellmap" -q serve "$dir/graph.yaml" --out "$dir/out" --port 0 >"$dir/serve.out" 2>"$dir/serve.err" &
  pid=$!
  for _ in $(seq 300); do
    origin=$(sed -n 's|^cellmap serve: \(http://[^/]*\)/.*|\1|p' "$dir/serve.out")
    [ -n "$origin" ] && grep -q "writes:" "$dir/serve.out" && break
    kill -0 "$pid" 2>/dev/null || { cat "$dir/serve.err"; fail "serve of $dir/graph.yaml exited"; }
    sleep 0.1
  done
  [ -n "$origin" ] || fail "serve of $dir/graph.yaml did not start"
  curl -s "$origin/api/state" >"$dir/state"
  [ "$(json 'j.files.zones.file' <"$dir/state")" = zones.yaml ] || fail "$dir: serve found no zones file: $(cat "$dir/state")"
  # The table made 1 m on each side and a box added; the cylinder left alone.
  json "JSON.stringify({ revision: j.revision, zones: { ...j.files.zones.doc, zones: [
      { ...j.files.zones.doc.zones[0], size: [1, 1, 1] }, j.files.zones.doc.zones[1],
      { name: 'added', kind: 'keep_out', shape: 'box', position: [0, 1, 0.5], size: [0.5, 0.5, 0.5] }] } })" \
    <"$dir/state" >"$dir/body"
  code=$(curl -s -o "$dir/reply" -w '%{http_code}' -H 'Content-Type: application/json' --data-binary @"$dir/body" \
    "$origin/api/save")
  [ "$code" = 200 ] || fail "$dir: the save answered $code: $(cat "$dir/reply")"
  kill "$pid"
  wait "$pid" 2>/dev/null || true
  pid=
}

for reader in example.zone_boxes zones.read; do
  mkdir -p "$work/$reader"
  cp "$src/docs/example-plugin/test/zones.yaml" "$work/$reader/zones.yaml"
  printf 'cellmap: 1\nnodes:\n  - id: zones\n    type: %s\n    params: {path: zones.yaml}\n' "$reader" >"$work/$reader/graph.yaml"
  serve_and_save "$work/$reader"
done
cmp -s "$src/docs/example-plugin/test/zones.yaml" "$work/example.zone_boxes/zones.yaml" && fail "the save left the zone file as it was"
cmp "$work/example.zone_boxes/zones.yaml" "$work/zones.read/zones.yaml" ||
  fail "the same save wrote other bytes for example.zone_boxes than for zones.read"
# The re-run read the saved file: 1 + 0.125 m³ of boxes, the figure the plugin declared.
figure=$(json "JSON.stringify(j.figures)" <"$work/example.zone_boxes/reply")
[ "$figure" = '[{"label":"box volume","unit":"m³","decimals":3,"value":1.125}]' ] ||
  fail "the page got the figures $figure, not the box volume of the saved file"
# Two readers of two zone files: the editor would rewrite one and leave the other unseen, so serve refuses the graph.
mkdir -p "$work/two"
cp "$src/docs/example-plugin/test/zones.yaml" "$work/two/a.yaml"
cp "$src/docs/example-plugin/test/zones.yaml" "$work/two/b.yaml"
printf 'cellmap: 1\nnodes:\n  - id: a\n    type: example.zone_boxes\n    params: {path: a.yaml}\n  - id: b\n    type: zones.read\n    params: {path: b.yaml}\n' >"$work/two/graph.yaml"
msg=$("$cellmap" -q serve "$work/two/graph.yaml" --out "$work/two/out" --port 0 2>&1 >/dev/null) && fail "serve took a graph with two zone files"
[ "$msg" = "error: the graph reads two zones_file files, $work/two/a.yaml and $work/two/b.yaml (node 'b'); the editor rewrites one of each role" ] ||
  fail "two zone files refused with: $msg"
echo "serve: example.zone_boxes (built out of tree) has its zones file found by role and saved as zones.read's is"
