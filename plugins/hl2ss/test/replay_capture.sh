#!/usr/bin/env bash
# A simulated cell served by `cellmap replay` on loopback, recorded by graphs/hl2ss/capture.yaml through the real
# client, and both recordings mapped by graphs/cell_raw_depth.yaml: the captured one must give the same map.
# Every wait is bounded (the capture by `timeout`, the replay by its linger, the port by 10 s of polling).
set -euo pipefail
cellmap=$(realpath "$1")
src=$2
frames=${3:-20}
tmp=$(mktemp -d /tmp/cellmap-hl2ss-XXXXXX)
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; [ -n "${CELLMAP_KEEP_HL2SS:-}" ] || rm -rf "$tmp"' EXIT
"$cellmap" -q run "$src/graphs/simulate_cell.yaml" --set frames="$frames" --out "$tmp/cell" >/dev/null
(cd "$tmp" && exec "$cellmap" replay "$tmp/cell" --port 0 --mesh-port 0 --rate 20 --linger 1) >"$tmp/replay.out" 2>"$tmp/replay.log" &
pid=$!
port=
for _ in $(seq 100); do
  port=$(grep -o 'long throw on 127.0.0.1:[0-9]*' "$tmp/replay.log" | grep -o '[0-9]*$' || true)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "FAIL: the replay did not start"; cat "$tmp/replay.log"; exit 1; }
timeout 120 "$cellmap" run "$src/graphs/hl2ss/capture.yaml" --set port="$port" --set reconnect_for=1 \
  --out "$tmp/capture" >/dev/null 2>"$tmp/capture.log" || { echo "FAIL: capture"; cat "$tmp/capture.log"; exit 1; }
wait "$pid" || { echo "FAIL: replay"; cat "$tmp/replay.log"; exit 1; }
pid=
recorded=$(ls "$tmp/capture/recording/Depth Long Throw" | grep -c '^[0-9]*\.pgm$')
[ "$recorded" = "$frames" ] || { echo "FAIL: $recorded of $frames frames recorded"; cat "$tmp/capture.log"; exit 1; }
for r in cell/recording capture/recording; do
  "$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$tmp/$r" --out "$tmp/map-${r%%/*}" >/dev/null
done
python3 - "$tmp/map-cell/run-report.json" "$tmp/map-capture/run-report.json" <<'PY'
import json, sys
def metrics(path):
    out = {}
    for n in json.load(open(path))["nodes"]:
        for k, v in n.get("metrics", {}).items():
            out[n["id"] + "." + k] = v
    return out
a, b = metrics(sys.argv[1]), metrics(sys.argv[2])
# Measured on the 20-frame cell: the fuser kept 971 964 points of the captured recording against 971 967 of the
# original (the rays and poses travel as float32: a few pixels fall the other side of the range limits); the map,
# the workspace voxels and the robot's pose (within 1 um) came out the same.
checks = [("fuse.points", 1e-4), ("write_map.points", 0), ("clean/voxel.voxels", 0),
          ("workspace/finish/contact.occupied", 0), ("workspace/write_pose.x", 1e-4), ("workspace/write_pose.y", 1e-4),
          ("workspace/write_pose.z", 1e-4)]
ok = True
for key, tol in checks:
    x, y = a.get(key), b.get(key)
    good = x is not None and y is not None and abs(x - y) <= tol * (abs(x) if key.endswith("points") else 1)
    print(f"{'ok' if good else 'FAIL'} {key}: original {x}, captured {y}")
    ok &= good
sys.exit(0 if ok else 1)
PY
