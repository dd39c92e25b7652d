#!/usr/bin/env bash
# Benchmarks of `cellmap live` on a simulated walk replayed over hl2ss's protocol on loopback (not a test: the
# figures go into docs/live.md). Usage: live_bench.sh CELLMAP OUT [RUNS] [SUSTAINED_MINUTES] [ENDS]
#  1. the demo walk (144 frames) at the headset's 5 Hz, RUNS times: frame to map (a frame's arrival to the end of
#     the first pass holding it: the workspace written and ready for the page), median and p95 over every frame;
#     the per-frame fusion; the last frame's latency; the last pass against `cellmap run` on the captured recording;
#  2. with SUSTAINED_MINUTES > 0: the walk looped at 5 Hz (RATE=N: N frames a second, to find the fastest rate the
#     per-frame fusion keeps up with) for that long, the process's RSS and CPU sampled every 5 s, the passes' time
#     over the walk, the per-frame fusion and the walk's end (SIGINT) to the final files;
#  3. with ENDS > 0: the walk ended by the person (SIGINT, as the first Ctrl-C) at its 144th frame while the stream
#     goes on (the replay loops), ENDS times: the walk's end to the final files (live-report.json's end_to_final_ms)
#     and to the process's exit, medians; the last pass against `cellmap run` on the captured recording.
set -euo pipefail
cellmap=$(realpath "$1")
out=$(realpath -m "$2")
runs=${3:-3}
minutes=${4:-0}
ends=${5:-0}
here=$(cd "$(dirname "$0")/../../.." && pwd)
mkdir -p "$out"
[ -d "$out/cell" ] || "$cellmap" -q run "$here/graphs/simulate_cell.yaml" --set frames=144 --out "$out/cell" >/dev/null
. "$here/plugins/hl2ss/scripts/replay_lib.sh"
replay() {  # ARGS...: sets rpid and port
  start_replay "$out" "$out/replay.log" "$cellmap" "$out/cell" --port 0 --mesh-port 0 --rate "${rate:-5}" --linger 1 "$@"
  rpid=$REPLAY_PID
  port=$REPLAY_PORT
}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for i in $(seq "$runs"); do
  rm -rf "$out/run$i" "$out/batch$i"
  replay
  "$cellmap" -q live "$here/graphs/cell_live.yaml" --hl2ss "127.0.0.1:$port" --no-serve --set reconnect_for=1 -j2 \
    --out "$out/run$i" >/dev/null 2>"$out/run$i.err"
  wait "$rpid" || true
  "$cellmap" -q run "$here/graphs/cell_raw_depth.yaml" --set recording="$out/run$i/recording" -j2 --out "$out/batch$i" >/dev/null 2>&1
  same=yes
  for f in map.pcd workspace.bt workspace.ot robot_pose.yaml zones.scene; do cmp -s "$out/run$i/$f" "$out/batch$i/$f" || same="no ($f)"; done
  echo "run $i: last pass equals the batch run on the captured recording: $same"
done
[ "$runs" -gt 0 ] && python3 - "$out" "$runs" <<'PY'
import json, statistics, sys
out, runs = sys.argv[1], int(sys.argv[2])
lat, adds, passes, last = [], [], [], []
for i in range(1, runs + 1):
    r = json.load(open(f"{out}/run{i}/live-report.json"))
    lat += r["latency_ms"]; last.append(r["latency_ms"][-1])
    passes += [p["ms"] for p in r["pass_list"] if p["ok"]]
    adds.append((r["add_ms_median"], r["add_ms_p95"]))
def q(v, f): v = sorted(v); return v[min(len(v) - 1, int(f * (len(v) - 1) + 0.5))]
print(f"frame to map over {len(lat)} frames of {runs} walks: median {q(lat, .5):.0f} ms, p95 {q(lat, .95):.0f} ms")
print(f"the last frame's: {', '.join(f'{x:.0f}' for x in last)} ms")
print(f"passes: {len(passes)}, median {q(passes, .5):.0f} ms, p95 {q(passes, .95):.0f} ms")
print("per-frame fusion (median / p95 of each walk): " + ", ".join(f"{a:.1f} / {b:.1f} ms" for a, b in adds))
PY
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
for i in $(seq "$ends"); do
  rm -rf "$out/end$i" "$out/end$i-batch"
  replay --loops 1000
  "$cellmap" live "$here/graphs/cell_live.yaml" --hl2ss "127.0.0.1:$port" --no-serve -j2 --out "$out/end$i" \
    >/dev/null 2>"$out/end$i.err" &
  lpid=$!
  poses="$out/end$i/recording/Depth Long Throw_rig2world.txt"
  until [ "$(cat "$poses" 2>/dev/null | wc -l)" -ge 144 ]; do sleep 0.02; done
  t0=$(date +%s%N)
  kill -INT "$lpid"
  wait "$lpid" || echo "end $i: cellmap live exited $?"
  t1=$(date +%s%N)
  kill "$rpid" 2>/dev/null || true
  wait "$rpid" 2>/dev/null || true
  echo "$(( (t1 - t0) / 1000000 ))" >"$out/end$i.exit_ms"
  "$cellmap" -q run "$here/graphs/cell_raw_depth.yaml" --set recording="$out/end$i/recording" -j2 --out "$out/end$i-batch" >/dev/null 2>&1
  same=yes
  for f in map.pcd workspace.bt workspace.ot robot_pose.yaml zones.scene; do cmp -s "$out/end$i/$f" "$out/end$i-batch/$f" || same="no ($f)"; done
  echo "end $i: SIGINT to exit $(cat "$out/end$i.exit_ms") ms; last pass equals the batch run on the captured recording: $same"
done
[ "$ends" -gt 0 ] && python3 - "$out" "$ends" <<'PY'
import json, statistics, sys
out, ends = sys.argv[1], int(sys.argv[2])
exits = [int(open(f"{out}/end{i}.exit_ms").read()) for i in range(1, ends + 1)]
reports = [json.load(open(f"{out}/end{i}/live-report.json")) for i in range(1, ends + 1)]
final = [r["end_to_final_ms"] for r in reports if "end_to_final_ms" in r]
print(f"walk end (SIGINT at frame 144) to exit over {ends} ends: median {statistics.median(exits):.0f} ms "
      f"(min {min(exits)}, max {max(exits)})")
if final:
    print(f"walk end to final files: median {statistics.median(final):.0f} ms (min {min(final):.0f}, max {max(final):.0f})")
print("frames in the last pass: " + ", ".join(str(r["last_pass"]["frames"]) for r in reports))
PY
echo "load after the ends: $(cut -d' ' -f1-3 /proc/loadavg)"
if [ "$minutes" -gt 0 ]; then
  rm -rf "$out/sustained"
  rate=${RATE:-5} replay --loops 1000
  "$cellmap" -q live "$here/graphs/cell_live.yaml" --hl2ss "127.0.0.1:$port" --no-serve --set reconnect_for=1 -j2 \
    --out "$out/sustained" >/dev/null 2>"$out/sustained.err" &
  lpid=$!
  echo "seconds rss_mb cpu_s"
  t0=$(date +%s)
  tck=$(getconf CLK_TCK)
  while [ $(( $(date +%s) - t0 )) -lt $(( minutes * 60 )) ]; do
    sleep 5
    read -r utime stime < <(awk '{print $14, $15}' "/proc/$lpid/stat")
    echo "$(( $(date +%s) - t0 )) $(( $(awk '/VmRSS/ {print $2}' "/proc/$lpid/status") / 1024 )) $(( (utime + stime) / tck ))"
  done
  kill -INT "$lpid"
  wait "$lpid" || true
  kill "$rpid" 2>/dev/null || true
  python3 - "$out/sustained/live-report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
ps = r["pass_list"]
print(f"sustained: {r['frames']} frames, {r['integrated']} integrated in {r['rounds']} rounds, {len(ps)} passes; "
      f"per-frame fusion median {r['add_ms_median']:.1f} ms, p95 {r['add_ms_p95']:.1f} ms; "
      f"the end to the final files {r.get('end_to_final_ms', 0):.0f} ms")
for p in ps[:: max(1, len(ps) // 10)] + ps[-1:]: print(f"  pass at {p['frames']} frames: {p['ms']:.0f} ms {'ok' if p['ok'] else p.get('error', '')[:80]}")
PY
fi
