#!/usr/bin/env bash
# `cellmap live` following a recording (graphs/cell_live_replay.yaml: mapping.read_stream_recorder with `pace`,
# docs/live.md "Following a recording") through the real runner, on a simulated cell's recording (5 Hz):
# - at the recording's own rate (20 frames: 3.8 s), the walk's last pass writes the files that
#   `cellmap run graphs/cell_raw_depth.yaml` writes from the same recording, after more than one pass, with every
#   frame integrated;
# - with the joint alignment on 10 frames (align_frames), refitted on the floor's schedule, the same;
# - ended by the person (Ctrl-C) at a quarter of the rate, the release stops there, and the last pass writes what
#   the batch run writes from the frames released;
# - mapping.read_depth_folder (a Redwood folder, at its `rate`) followed live fuses what its batch run fuses, and so
#   does mapping.read_tum on the same frames written in the TUM layout;
# - the refusals: a pace out of bounds, a graph without a live source, --hl2ss on a graph that streams none.
#   live_replay.sh CELLMAP SOURCE_DIR [FRAMES]
set -euo pipefail
cellmap=$(realpath "$1")
src=$2
frames=${3:-20}
tmp=$(mktemp -d /tmp/cellmap-live-replay-XXXXXX)
live_pid=
trap '[ -n "$live_pid" ] && kill "$live_pid" 2>/dev/null; [ -n "${CELLMAP_KEEP_LIVE:-}" ] || rm -rf "$tmp"' EXIT
. "$(dirname "$0")/../../../framework/testing/live_checks.sh"
"$cellmap" -q run "$src/graphs/simulate_cell.yaml" --set frames="$frames" --out "$tmp/cell" >/dev/null
recording=$tmp/cell/recording

# same NAME FILES [--set ...]: the batch run of the recording (with the --set given) writes NAME's files.
same() {
  local name=$1 files=$2
  shift 2
  "$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$recording" "$@" --out "$tmp/$name-batch" -j2 \
    >/dev/null 2>"$tmp/$name-batch.err" || { cat "$tmp/$name-batch.err"; fail "$name: the batch run"; }
  # shellcheck disable=SC2086
  same_files "$name" "$tmp/$name-batch" $files
  echo "ok $name: the last pass's files equal the batch run's"
}
# The recording at its own rate, to its end.
timeout 300 "$cellmap" live "$src/graphs/cell_live_replay.yaml" --set recording="$recording" --set pace=1 --no-serve \
  --period 0.3 --out "$tmp/paced" -j2 >"$tmp/paced.table" 2>"$tmp/paced.err" ||
  { tail -20 "$tmp/paced.err"; fail "paced: cellmap live"; }
same paced "map.pcd workspace.bt workspace.ot robot_pose.yaml zones.scene workspace_cloud.pcd"
check paced "r['frames'] == $frames and r['integrated'] == $frames and r['ended'] and not r['end_asked'] and r['passes'] >= 2 and r['last_pass']['ok'] and m['recording.frames'] == $frames and m['cell/fuse.frames'] == $frames"

# The joint alignment on a bounded set of frames (align_frames) is refitted on the floor's schedule, not every pass:
# the frames are still fused as they come, and the walk's last pass is the batch run's with the same parameters.
timeout 300 "$cellmap" live "$src/graphs/cell_live_replay.yaml" --set recording="$recording" --set pace=2 \
  --set align=joint --set align_frames=10 --no-serve --period 0.3 --out "$tmp/aligned" -j2 >/dev/null 2>"$tmp/aligned.err" ||
  { tail -20 "$tmp/aligned.err"; fail "aligned: cellmap live"; }
same aligned "map.pcd workspace.bt robot_pose.yaml zones.scene" --set align=joint --set align_frames=10
check aligned "r['integrated'] == $frames and r['rounds'] >= 5 and r['passes'] >= 2 and r['last_pass']['ok'] and m['cell/fuse.align_aligned'] == 10 and m['cell/fuse.live_calibration'].startswith(\"the joint alignment's field\")"

# Ended by the person: at a quarter of the rate the walk would take 15 s; the Ctrl-C once a pass on 5 frames is
# written ends it there (the release looks at the stop every 10 ms).
"$cellmap" live "$src/graphs/cell_live_replay.yaml" --set recording="$recording" --set pace=0.25 --no-serve \
  --period 0.3 --out "$tmp/ended" -j2 >"$tmp/ended.table" 2>"$tmp/ended.err" &
live_pid=$!
passed() {
  python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['metrics']['cell/fuse.frames'])" \
    "$tmp/ended/run-report.json" 2>/dev/null || echo 0
}
for _ in $(seq 600); do
  [ "$(passed)" -ge 5 ] && break
  sleep 0.1
done
kill -INT "$live_pid"
timeout 120 tail --pid="$live_pid" -f /dev/null || fail "ended: the live run did not end"
wait "$live_pid" || { tail "$tmp/ended.err"; fail "ended: cellmap live exited $?"; }
live_pid=
grep -qF "interrupt: ending the walk; its last pass runs now" "$tmp/ended.err" || fail "ended: no line for the walk's end"
released=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['frames'])" "$tmp/ended/live-report.json")
same ended "map.pcd workspace.bt robot_pose.yaml" --set frames="$released"
check ended "r['end_asked'] and r['ended'] and r['last_pass']['ok'] and 5 <= r['frames'] < $frames and r['integrated'] == r['frames'] and m['recording.frames'] == r['frames'] and r['end_to_final_ms'] > 0"

# Another reader, another layout: the 5 Redwood frames of a depth folder (no timestamps: its `rate`, 30 Hz) at
# a fifth of their rate, fused frame by frame by a graph without the cell; the last pass fuses what the batch run
# (paced, so that `rate` is read, but published at once at its end) does.
timeout 120 "$cellmap" live "$src/plugins/mapping/test/graphs/redwood_paced.yaml" --set pace=0.2 --no-serve --period 0.1 \
  --out "$tmp/folder" -j2 >/dev/null 2>"$tmp/folder.err" || { tail -20 "$tmp/folder.err"; fail "folder: cellmap live"; }
"$cellmap" -q run "$src/plugins/mapping/test/graphs/redwood_paced.yaml" --set pace=100 --out "$tmp/folder-batch" -j2 \
  >/dev/null 2>"$tmp/folder-batch.err" || { cat "$tmp/folder-batch.err"; fail "folder: the batch run"; }
batch_points=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['metrics']['fuse.points'])" \
  "$tmp/folder-batch/run-report.json")
folder_points=$batch_points
check folder "r['frames'] == 5 and r['integrated'] == 5 and r['rounds'] >= 2 and r['ended'] and r['last_pass']['ok'] and m['read.frames'] == 5 and m['fuse.frames'] == 5 and m['fuse.points'] == $batch_points"

# And a third: the same frames in the TUM layout (mapping.read_tum: a frame list and quaternion poses by timestamp,
# 0.2 s apart), at half their rate.
mkdir -p "$tmp/tum-seq"
ln -s "$(realpath "$src/tests/data/rgbd/redwood-icl-livingroom-5/depth")" "$tmp/tum-seq/depth"
python3 - "$src/tests/data/rgbd/redwood-icl-livingroom-5/trajectory.log" "$tmp/tum-seq" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
depth, truth = ["# timestamp filename"], ["# timestamp tx ty tz qx qy qz qw"]
for i in range(5):
    m = [[float(v) for v in lines[5 * i + 1 + r].split()] for r in range(4)]
    # The rotation's quaternion (Shepperd: from the largest of w, x, y, z).
    t = m[0][0] + m[1][1] + m[2][2]
    if t > 0:
        s = (t + 1) ** 0.5 * 2; w, x, y, z = s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = (1 + m[0][0] - m[1][1] - m[2][2]) ** 0.5 * 2; w, x, y, z = (m[2][1] - m[1][2]) / s, s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s
    elif m[1][1] > m[2][2]:
        s = (1 + m[1][1] - m[0][0] - m[2][2]) ** 0.5 * 2; w, x, y, z = (m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s
    else:
        s = (1 + m[2][2] - m[0][0] - m[1][1]) ** 0.5 * 2; w, x, y, z = (m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4
    stamp = "%.6f" % (1000 + 0.2 * i)
    depth.append("%s depth/%05d.png" % (stamp, i))
    truth.append("%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g" % (stamp, m[0][3], m[1][3], m[2][3], x, y, z, w))
open(sys.argv[2] + "/depth.txt", "w").write("\n".join(depth) + "\n")
open(sys.argv[2] + "/groundtruth.txt", "w").write("\n".join(truth) + "\n")
PY
timeout 120 "$cellmap" live "$src/plugins/mapping/test/graphs/tum_paced.yaml" --set folder="$tmp/tum-seq" --set pace=0.5 \
  --no-serve --period 0.1 --out "$tmp/tum" -j2 >/dev/null 2>"$tmp/tum.err" ||
  { tail -20 "$tmp/tum.err"; fail "tum: cellmap live"; }
"$cellmap" -q run "$src/plugins/mapping/test/graphs/tum_paced.yaml" --set folder="$tmp/tum-seq" --set pace=0 \
  --out "$tmp/tum-batch" -j2 >/dev/null 2>"$tmp/tum-batch.err" || { cat "$tmp/tum-batch.err"; fail "tum: the batch run"; }
batch_points=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['metrics']['fuse.points'])" \
  "$tmp/tum-batch/run-report.json")
check tum "r['frames'] == 5 and r['integrated'] == 5 and r['rounds'] >= 2 and r['ended'] and r['last_pass']['ok'] and m['read.frames'] == 5 and m['fuse.frames'] == 5 and m['fuse.points'] == $batch_points"
# The two layouts of the same frames and poses (the TUM one's through quaternions) fuse the same points.
[ "$batch_points" = "$folder_points" ] || fail "tum: $batch_points points, the depth folder's $folder_points"
echo "ok tum: the TUM layout fuses the depth folder's $folder_points points"

cd "$src/graphs"
at=$(grep -n -- 'pace: "${pace}"}$' cell_live_replay.yaml | cut -d: -f1)  # the line the error names the parameter at
refuse "pace out of bounds" 2 \
  "cell_live_replay.yaml:$at:44: error: parameter 'pace' of node 'recording' (mapping.read_stream_recorder) = 2000 is above its maximum 1000 times the recorded rate" \
  cell_live_replay.yaml --set recording="$recording" --set pace=2000
refuse "no live source" 2 \
  "error: cell_mesh.yaml: no live source (hl2ss.stream, mapping.read_depth_folder, mapping.read_hl2ss, mapping.read_stream_recorder, mapping.read_tum): a live run follows one" \
  cell_mesh.yaml --set mesh="$tmp/cell/spatial_mesh.obj"
refuse "--hl2ss without a stream" 2 \
  "error: cell_live_replay.yaml: no parameter 'host' for its live source 'recording' (mapping.read_stream_recorder)" \
  cell_live_replay.yaml --set recording="$recording" --hl2ss 127.0.0.1
