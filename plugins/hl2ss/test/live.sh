#!/usr/bin/env bash
# `cellmap live` through the real runner: a simulated cell served by `cellmap replay` on loopback is mapped
# while it streams (graphs/cell_live.yaml, --no-serve), and the walk's last pass must write the files that
# `cellmap run graphs/cell_raw_depth.yaml` writes from the recording the live run captured. Then the same with
# faults in the stream (counted, ridden out), and the refusals: no server, a graph without a live source, a bad
# --hl2ss. Every wait is bounded (the replay's linger, reconnect_for, timeout).
set -euo pipefail
cellmap=$(realpath "$1")
src=$2
frames=${3:-20}
tmp=$(mktemp -d /tmp/cellmap-live-XXXXXX)
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; [ -n "${CELLMAP_KEEP_LIVE:-}" ] || rm -rf "$tmp"' EXIT
. "$(dirname "$0")/../../../framework/testing/live_checks.sh"
"$cellmap" -q run "$src/graphs/simulate_cell.yaml" --set frames="$frames" --out "$tmp/cell" >/dev/null
. "$(dirname "$0")/../scripts/replay_lib.sh"
# replay NAME ARGS...: `cellmap replay` on a free port at RATE (10) frames a second; sets pid and port.
replay() {
  local name=$1
  shift
  start_replay "$tmp" "$tmp/$name.log" "$cellmap" "$tmp/cell" --port 0 --mesh-port 0 --rate "${RATE:-10}" --linger 1 "$@"
  pid=$REPLAY_PID
  port=$REPLAY_PORT
}
# live NAME [--set ...]: maps the running replay live; then the graph's batch twin, with the same --set, on the
# captured recording.
live() {
  local name=$1
  shift
  timeout 300 "$cellmap" live "$src/graphs/cell_live.yaml" --hl2ss "127.0.0.1:$port" --no-serve --period 0.3 \
    --set reconnect_for=1 "$@" --out "$tmp/$name" -j2 >"$tmp/$name.table" 2>"$tmp/$name.err" ||
    { tail -20 "$tmp/$name.err"; fail "$name: cellmap live"; }
  wait "$pid" || fail "$name: the replay"
  pid=
  "$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$tmp/$name/recording" "$@" --out "$tmp/$name-batch" -j2 \
    >/dev/null 2>"$tmp/$name-batch.err" || { cat "$tmp/$name-batch.err"; fail "$name: the batch run"; }
  same_files "$name" "$tmp/$name-batch" map.pcd workspace.bt workspace.ot robot_pose.yaml zones.scene workspace_cloud.pcd
  echo "ok $name: the last pass's files equal the batch run's on the captured recording"
}
replay clean
live clean
check clean "r['frames'] == $frames and r['integrated'] == $frames and r['ended'] and r['passes'] >= 2 and r['last_pass']['ok'] and m['cell/fuse.frames'] == $frames and m['stream.frames'] == $frames"

# With the bias given, not estimated, the last pass is the per-frame fusion itself (no batch re-fusion).
replay given
live given --set calibrate_range=off --set range_offset=0.004
check given "m['cell/fuse.range_calibration'] == 'off' and m['cell/fuse.frames'] == $frames and r['ended']"

# A walk longer than final_refit_frames ends with its map as fused, not with the batch fusion, and is compared
# with the batch map voxel by voxel (eval.map_agreement: the padded map's 2.5 cm voxels, both ways). Which frames
# the floor's fits saw depends on when the passes ran: in twelve runs the last fit saw 14-20 of the 20 frames, and
# the shares within one voxel of the other map were 98.5-100% (a last fit on all 20: the batch map itself). Before
# a fit the floor could not tell was tried again at 1.2 times its frames (it waited for 1.5), three of nine runs
# ended uncalibrated that way: 98.05% and 98.3%. Issue 25 asks 99% (docs/live.md, "Measured").
# At 4 frames a second, so that a pass refits the floor after the 10th frame and before the walk ends, even on a
# loaded machine (at 10, a pass of 1.5 s under load could miss it: the walk then ends with the batch fusion).
RATE=4 replay long
timeout 300 "$cellmap" live "$src/graphs/cell_live.yaml" --hl2ss "127.0.0.1:$port" --no-serve --period 0.3 \
  --set reconnect_for=1 --set final_refit_frames=0 --out "$tmp/long" -j2 >"$tmp/long.table" 2>"$tmp/long.err" ||
  { tail -20 "$tmp/long.err"; fail "long: cellmap live"; }
wait "$pid" || fail "long: the replay"
pid=
"$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$tmp/long/recording" --out "$tmp/long-batch" -j2 \
  >/dev/null 2>"$tmp/long-batch.err" || { cat "$tmp/long-batch.err"; fail "long: the batch run"; }
"$cellmap" -q run "$src/plugins/eval/graphs/map_agreement.yaml" --set map="$tmp/long/workspace.bt" \
  --set reference="$tmp/long-batch/workspace.bt" --set frame=base_link --out "$tmp/long-agree" >/dev/null 2>"$tmp/long-agree.err" ||
  fail "long: the maps' agreement"
check long "m['cell/fuse.final_map'].startswith('as fused frame by frame: $frames frames') and r['ended']"
python3 - "$tmp/long-agree/run-report.json" "$tmp/long/run-report.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))["metrics"]
a, b = m["agreement.map_agreeing_share"], m["agreement.reference_agreeing_share"]
l = json.load(open(sys.argv[2]))["metrics"]
print(f"{'ok' if min(a, b) >= 0.97 else 'FAIL'} long: within one voxel of the batch map: {a:.4f} of the live map's "
      f"{m['agreement.map_voxels']} voxels, {b:.4f} of the batch's {m['agreement.reference_voxels']} "
      f"(equal: {m['agreement.map_equal_share']:.4f}; {l['cell/fuse.live_calibration']}, "
      f"{l['cell/fuse.frames_levelled_live']} frames levelled after it)")
sys.exit(0 if min(a, b) >= 0.97 else 1)
PY

# A drop (the frame comes again), a corrupt PNG and an invalid pose (each skipped and counted).
replay faults --fault drop@3 --fault corrupt_png@5 --fault invalid_pose@8
live faults
check faults "m['stream.corrupt_frames'] == 1 and m['stream.invalid_poses'] == 1 and m['stream.reconnects'] >= 1 and m['cell/fuse.frames'] == $frames - 2 and r['ended']"

# The person ends the walk (Ctrl-C, as the page's button does): the stream would go on (the replay loops), the
# last pass runs on the frames so far, the run exits 0 and its files are the batch run's on what was captured.
replay ended --loops 1000
"$cellmap" live "$src/graphs/cell_live.yaml" --hl2ss "127.0.0.1:$port" --no-serve --period 0.3 --out "$tmp/ended" -j2 \
  >"$tmp/ended.table" 2>"$tmp/ended.err" &
live_pid=$!
for _ in $(seq 300); do
  [ -f "$tmp/ended/run-report.json" ] && break
  sleep 0.1
done
kill -INT "$live_pid"
timeout 120 tail --pid="$live_pid" -f /dev/null || fail "ended: the live run did not end"
wait "$live_pid" || { tail "$tmp/ended.err"; fail "ended: cellmap live exited $?"; }
kill "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
pid=
grep -qF "interrupt: ending the walk; its last pass runs now" "$tmp/ended.err" || fail "ended: no line for the walk's end"
"$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$tmp/ended/recording" --out "$tmp/ended-batch" -j2 \
  >/dev/null 2>&1 || fail "ended: the batch run"
same_files ended "$tmp/ended-batch" map.pcd workspace.bt robot_pose.yaml
check ended "r['end_asked'] and r['ended'] and r['last_pass']['ok'] and m['stream.frames'] == r['frames'] and r['end_to_final_ms'] > 0"

# A port nothing listens on: the one the last replay used, now closed. From the graphs' folder, so that the lines
# name them as given.
cd "$src/graphs"
at=$(grep -n -- "- id: stream$" cell_live.yaml | cut -d: -f1)  # the line the error names the node at
refuse "no server" 1 "error: node 'stream' (hl2ss.stream, cell_live.yaml:$at:9): 127.0.0.1:$port: no hl2ss long-throw server answered for 0.2 s (127.0.0.1:$port: cannot connect: Connection refused)" \
  cell_live.yaml --hl2ss "127.0.0.1:$port" --set reconnect_for=0.2
refuse "no live source" 2 "error: cell_mesh.yaml: no live source (hl2ss.stream, mapping.read_depth_folder, mapping.read_hl2ss, mapping.read_stream_recorder, mapping.read_tum): a live run follows one" \
  cell_mesh.yaml --set mesh="$tmp/cell/spatial_mesh.obj" --hl2ss 127.0.0.1
refuse "bad port" 2 "error: --hl2ss: '127.0.0.1:99999': the port must be a number from 1 to 65535" cell_live.yaml \
  --hl2ss 127.0.0.1:99999
