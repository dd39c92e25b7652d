#!/usr/bin/env bash
# Kills `cellmap serve` with SIGKILL at KILLS moments spread over a save that changes two files (the edits and
# the zones), from the request to past its reply. After every kill the server is started again on the same
# files: both files are then as before the save (always, unless its run had finished), or both as the save wrote
# them, never one of each or a part; a save that replied 200 is kept; no temporary file is left beside them;
# and the save sent again to the restarted server writes both.
#   serve_sigkill.sh CELLMAP SOURCE_DIR [KILLS]
set -euo pipefail
cellmap=$1
src=$2
kills=${3:-12}
work=$(mktemp -d /tmp/cellmap-serve-kill-XXXXXX)
pid=
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$work"' EXIT
cp -r "$src/graphs" "$work/graphs"
"$cellmap" -q run "$src/graphs/simulate_cell.yaml" --set frames=10 --out "$work/cell" >/dev/null
cells=$work/graphs/cells
fail() { echo "FAIL: $*"; exit 1; }
# A step of this script's own that fails without a word (curl -s, a grep) still names its line. Not inherited by
# the functions and subshells (no set -E): the save sent in the background fails by design when its server is killed.
trap 'echo "FAIL: line $LINENO exited $?"' ERR

start() {  # starts the server; sets pid and origin
  # Emptied here, not by the background job's redirection: that runs later, and the loop below could read the
  # previous server's port from the file first.
  : >"$work/serve.out"
  : >"$work/serve.err"
  "$cellmap" -q serve "$work/graphs/cell_mesh.yaml" --set "mesh=$work/cell/spatial_mesh.obj" --out "$work/out" \
    --port 0 >>"$work/serve.out" 2>>"$work/serve.err" &
  pid=$!
  for _ in $(seq 600); do
    origin=$(sed -n 's|^cellmap serve: \(http://[^/]*\)/.*|\1|p' "$work/serve.out")
    [ -n "$origin" ] && grep -q "writes:" "$work/serve.out" && return 0
    kill -0 "$pid" 2>/dev/null || { cat "$work/serve.err"; fail "serve exited"; }
    sleep 0.1
  done
  fail "serve did not start"
}
field() { node -e "let s = ''; process.stdin.on('data', (d) => s += d).on('end', () => console.log(JSON.parse(s)$1))"; }
# A save that adds voxel k to the edits and moves the walkway zone to x = k / 100.
body() {
  local state=$1 k=$2
  node -e "
    const s = JSON.parse(process.argv[1]), k = +process.argv[2], f = s.files;
    const edits = { ...f.edits.doc, edits: [...(f.edits.doc.edits || []), { op: 'add', at: [0.325 + 0.05 * k, -0.475, 0.925] }] };
    const zones = { ...f.zones.doc, zones: f.zones.doc.zones.map((z) => z.name === 'walkway' ? { ...z, position: [k / 100, z.position[1], z.position[2]] } : z) };
    console.log(JSON.stringify({ revision: s.revision, edits, zones }));" "$state" "$k"
}
save() { curl -s -o "$work/reply" -w '%{http_code}' -H 'Content-Type: application/json' --data-binary @"$work/body" "$origin/api/save"; }
texts() { cat "$cells/demo_edits.yaml" "$cells/demo_zones.yaml" | sha256sum | cut -d' ' -f1; }

start
# How long a save takes here (the machine may be loaded): the kills spread over it and a little past it.
curl -s "$origin/api/state" >"$work/state"
body "$(cat "$work/state")" 0 >"$work/body"
t0=$(date +%s%N)
[ "$(save)" = 200 ] || { cat "$work/reply"; fail "a save before the kills was refused"; }
t_save=$(( ($(date +%s%N) - t0) / 1000000 ))
echo "a save of two files takes $t_save ms"

old_seen=0 new_seen=0 recovered=0
report() { sha256sum "$work/out/run-report.json" | cut -d' ' -f1; }
for ((k = 1; k <= kills; ++k)); do
  curl -s "$origin/api/state" >"$work/state"
  before=$(texts)
  report_before=$(report)
  body "$(cat "$work/state")" "$k" >"$work/body"
  delay_ms=$(( t_save * 12 * (k - 1) / (10 * (kills - 1)) ))
  delay=$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))
  rm -f "$work/code"
  (save >"$work/code" 2>/dev/null) &
  client=$!
  sleep "$delay"
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
  wait "$client" 2>/dev/null || true
  pid=
  code=$(cat "$work/code" 2>/dev/null || true)
  # Whether the save's run had written its outputs (the report is rewritten by every run) before the kill.
  report_after=$(report)
  start
  grep -q "a save was cut short" "$work/serve.err" && recovered=$((recovered + 1))
  after=$(texts)
  ls -a "$cells" | grep -q '\.tmp$' && fail "kill $k at $delay_ms ms: a temporary file is left: $(ls -a "$cells" | grep '\.tmp$')"
  if [ "$after" = "$before" ]; then
    [ "$code" = 200 ] && fail "kill $k at $delay_ms ms: a save that replied 200 is lost"
    old_seen=$((old_seen + 1))
    # The interrupted save, sent again, writes what it would have written.
    curl -s "$origin/api/state" >"$work/state"
    body "$(cat "$work/state")" "$k" >"$work/body"
    [ "$(save)" = 200 ] || { cat "$work/reply"; fail "kill $k: a save after the restart was refused"; }
  else
    [ "$code" != 200 ] && [ "$report_after" = "$report_before" ] &&
      fail "kill $k at $delay_ms ms: the files of a save whose run had not finished (the previous files are gone)"
    new_seen=$((new_seen + 1))
  fi
  # Either way the files now hold save k whole: voxel k in the edits and the walkway at x = k / 100.
  grep -q "at: \[$(node -e "console.log(0.325 + 0.05 * $k)")," "$cells/demo_edits.yaml" ||
    fail "kill $k at $delay_ms ms: the edits file does not hold the save's voxel"
  grep -q "name: walkway, .*position: \[$(node -e "console.log($k / 100)")," "$cells/demo_zones.yaml" ||
    fail "kill $k at $delay_ms ms: the zone file does not hold the save's walkway (edits and zones disagree)"
  [ "$(texts)" != "$before" ] || fail "kill $k: nothing was saved"
done
[ "$recovered" -gt 0 ] || fail "no kill landed inside a save (no journal was found at a restart)"
echo "PASS: $kills kills: $old_seen left the files as before the save ($recovered of them put back from the journal" \
  "at the restart), $new_seen after the save had finished"
