#!/usr/bin/env bash
# The demo walk mapped live: `cellmap replay` serves a simulated cell's recording over hl2ss's protocol on
# loopback, as a HoloLens 2 running hl2ss would, and `cellmap live` maps it while it streams (graphs/cell_live.yaml).
# Usage: run_live_demo.sh CELLMAP CELL OUT [RATE] [--serve]: with --serve the editor page follows the walk (its
# address is printed; Ctrl-C ends the walk, a second Ctrl-C the page); without, it maps to the walk's end and exits.
set -euo pipefail
cellmap=$(realpath "$1")
cell=$(realpath "$2")
out=$(realpath -m "$3")
rate=${4:-5}
serve=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
log=$(mktemp)
. "$here/../plugins/hl2ss/scripts/replay_lib.sh"
start_replay . "$log" "$cellmap" "$cell" --port 0 --rate "$rate" --linger 1
trap 'kill $REPLAY_PID 2>/dev/null || true; rm -f "$log"' EXIT
port=$REPLAY_PORT
rm -rf "$out"
if [ "$serve" = "--serve" ]; then
  "$cellmap" live "$here/cell_live.yaml" --hl2ss "127.0.0.1:$port" --set reconnect_for=2 --out "$out"
else
  "$cellmap" -q live "$here/cell_live.yaml" --hl2ss "127.0.0.1:$port" --set reconnect_for=1 --no-serve --out "$out" >/dev/null
  python3 - "$out/live-report.json" "$out/run-report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); m = json.load(open(sys.argv[2]))["metrics"]
ok = [p for p in r["pass_list"] if p["ok"]]
print(f"live: {r['frames']} frames, {r['passes']} passes ({len(ok)} ok, each {min(p['ms'] for p in ok):.0f}-"
      f"{max(p['ms'] for p in ok):.0f} ms); frame to map median {r['latency_ms_median']:.0f} ms, p95 "
      f"{r['latency_ms_p95']:.0f} ms; per-frame fusion median {r['add_ms_median']:.1f} ms, p95 {r['add_ms_p95']:.1f} ms; range bias: "
      f"{m.get('cell/fuse.live_calibration', m.get('cell/fuse.range_calibration'))}")
PY
fi
