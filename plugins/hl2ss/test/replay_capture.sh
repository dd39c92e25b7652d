#!/usr/bin/env bash
# A simulated cell served by `cellmap replay` on loopback, recorded by graphs/hl2ss/capture.yaml through the real
# client, and both recordings mapped by graphs/cell_raw_depth.yaml: the captured one must give the same map. The
# cell's spatial mesh comes back through graphs/hl2ss/surfaces.yaml, and a second replay with every frame fault
# is captured with the faults counted.
# Every wait is bounded (the capture by `timeout`, the replay by its linger, the port by 10 s of polling).
set -euo pipefail
cellmap=$(realpath "$1")
src=$2
frames=${3:-20}
tmp=$(mktemp -d /tmp/cellmap-hl2ss-XXXXXX)
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; [ -n "${CELLMAP_KEEP_HL2SS:-}" ] || rm -rf "$tmp"' EXIT
"$cellmap" -q run "$src/graphs/simulate_cell.yaml" --set frames="$frames" --out "$tmp/cell" >/dev/null
. "$(dirname "$0")/../scripts/replay_lib.sh"
# replay NAME ARGS...: starts `cellmap replay` on free ports; sets pid, port and mesh_port.
replay() {
  local name=$1
  shift
  start_replay "$tmp" "$tmp/$name.log" "$cellmap" "$tmp/cell" --port 0 --mesh-port 0 --rate 20 --linger 1 "$@"
  pid=$REPLAY_PID
  port=$REPLAY_PORT
  mesh_port=$REPLAY_MESH_PORT
}
replay replay --mesh "$tmp/cell/spatial_mesh.obj"
# The mesh first: the replay's frames start when the capture connects, and it ends 1 s after the last one.
timeout 60 "$cellmap" -q run "$src/graphs/hl2ss/surfaces.yaml" --set port="$mesh_port" --out "$tmp/surfaces" >/dev/null ||
  { echo "FAIL: surfaces"; exit 1; }
python3 - "$tmp/cell/spatial_mesh.obj" "$tmp/surfaces/spatial_mesh.obj" <<'PY' || exit 1
import sys
def obj(path):
    v, f = [], 0
    for line in open(path):
        if line.startswith("v "): v.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("f "): f += 1
    return v, f
(va, fa), (vb, fb) = obj(sys.argv[1]), obj(sys.argv[2])
span = max(max(c[k] for c in va) - min(c[k] for c in va) for k in range(3))
worst = max(max(abs(p - q) for p, q in zip(a, b)) for a, b in zip(va, vb)) if len(va) == len(vb) else None
# SNORM16 positions: half the box over 32767 steps, one step at most (and the OBJ's own rounding).
ok = fa == fb and len(va) == len(vb) and worst <= span / 2 / 32767 + 1e-6
print(f"{'ok' if ok else 'FAIL'} mesh: {fb} of {fa} triangles, {len(vb)} of {len(va)} vertices, worst {worst} m (span {span:.2f} m)")
sys.exit(0 if ok else 1)
PY
timeout 120 "$cellmap" run "$src/graphs/hl2ss/capture.yaml" --set port="$port" --set reconnect_for=1 \
  --out "$tmp/capture" >/dev/null 2>"$tmp/capture.log" || { echo "FAIL: capture"; cat "$tmp/capture.log"; exit 1; }
wait "$pid" || { echo "FAIL: replay"; cat "$tmp/replay.log"; exit 1; }
pid=
# The same through the runner with faults: a drop and a stall (the frame comes again), a corrupt PNG and an
# invalid pose (skipped and counted).
replay faults --fault drop@3 --fault stall@11 --fault corrupt_png@5 --fault invalid_pose@8
timeout 120 "$cellmap" run "$src/graphs/hl2ss/capture.yaml" --set port="$port" --set reconnect_for=1 --set timeout=0.5 \
  --out "$tmp/faults" >/dev/null 2>"$tmp/faults-capture.log" || { echo "FAIL: capture with faults"; cat "$tmp/faults-capture.log"; exit 1; }
wait "$pid" || { echo "FAIL: replay with faults"; cat "$tmp/faults.log"; exit 1; }
pid=
python3 - "$tmp/faults/run-report.json" "$frames" <<'PY' || exit 1
import json, sys
m = {k: v for n in json.load(open(sys.argv[1]))["nodes"] for k, v in n.get("metrics", {}).items()}
want = {"frames": int(sys.argv[2]) - 2, "corrupt_frames": 1, "invalid_poses": 1, "reconnects": 3}
got = {k: m.get(k) for k in want}
print(f"{'ok' if got == want else 'FAIL'} capture with faults: {got}")
sys.exit(0 if got == want else 1)
PY
recorded=$(ls "$tmp/capture/recording/Depth Long Throw" | grep -c '^[0-9]*\.pgm$')
[ "$recorded" = "$frames" ] || { echo "FAIL: $recorded of $frames frames recorded"; cat "$tmp/capture.log"; exit 1; }
# Twice: as shipped, and with align none, which shows the transport alone (the joint alignment samples each
# frame's points, so a pixel either side of a range limit moves its answer by a few tenths of a mm).
for r in cell/recording capture/recording; do
  "$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$tmp/$r" --out "$tmp/map-${r%%/*}" >/dev/null
  "$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$tmp/$r" --set align=none \
    --out "$tmp/none-${r%%/*}" >/dev/null
done
python3 - "$tmp/none-cell/run-report.json" "$tmp/none-capture/run-report.json" \
  "$tmp/map-cell/run-report.json" "$tmp/map-capture/run-report.json" <<'PY'
import json, sys
def metrics(path):
    out = {}
    for n in json.load(open(path))["nodes"]:
        for k, v in n.get("metrics", {}).items():
            out[n["id"] + "." + k] = v
    return out
a, b = metrics(sys.argv[1]), metrics(sys.argv[2])
shipped_a, shipped_b = metrics(sys.argv[3]), metrics(sys.argv[4])
# Measured on the 20-frame cell: the fuser kept 971 964 points of the captured recording against 971 967 of the
# original (the rays and poses travel as float32: a few pixels fall the other side of the range limits). Those
# pixels move the range calibration's floor fit (calibrate_range auto) a hair: the map came out 349 652 points
# against 349 651, the 1 cm voxels 352 151 against 352 150, the workspace 50 200 occupied voxels against 50 216
# (0.03%), the robot's pose within 8 um. Counts are compared relative to the original, poses in metres.
checks = [("fuse.points", 1e-4), ("write_map.points", 1e-4), ("clean/voxel.voxels", 1e-4),
          ("workspace/finish/contact.occupied", 1e-3), ("workspace/write_pose.x", 1e-4),
          ("workspace/write_pose.y", 1e-4), ("workspace/write_pose.z", 1e-4)]
ok = True
# As shipped (align joint on 10 frames), measured on the same cell: 345 909 against 344 792 points (0.32%), 49 224
# against 49 128 occupied voxels (0.20%), the robot's pose within 0.31 mm.
shipped = [("fuse.points", 1e-2), ("workspace/finish/contact.occupied", 1e-2), ("workspace/write_pose.x", 1e-3),
           ("workspace/write_pose.y", 1e-3), ("workspace/write_pose.z", 1e-3)]
for label, (x_of, y_of), keys in (("align none", (a, b), checks), ("as shipped", (shipped_a, shipped_b), shipped)):
    for key, tol in keys:
        x, y = x_of.get(key), y_of.get(key)
        good = x is not None and y is not None and abs(x - y) <= tol * (1 if "write_pose" in key else abs(x))
        print(f"{'ok' if good else 'FAIL'} {label} {key}: original {x}, captured {y}")
        ok &= good
sys.exit(0 if ok else 1)
PY
