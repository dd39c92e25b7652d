#!/usr/bin/env bash
# `cellmap live` following the demo walk's recording (graphs/cell_live_replay.yaml, 144 frames at 5 Hz, pace 1:
# 28.6 s), not a test: the figures go into docs/live.md ("Following a recording").
#   live_replay_bench.sh CELLMAP OUT [RUNS] [ENDS]
#  1. RUNS walks to the recording's end: frame to written workspace (a frame's release to the end of the first pass
#     holding it), median and p95 over every frame; the last frame's; the passes; the per-frame fusion;
#  2. ENDS walks ended by the person (SIGINT, as the first Ctrl-C) 20 s in: end_to_final_ms;
#  and each last pass against `cellmap run graphs/cell_raw_depth.yaml` of the same frames (a line per file that differs).
set -euo pipefail
cellmap=$(realpath "$1")
out=$(realpath -m "$2")
runs=${3:-2}
ends=${4:-3}
src=$(cd "$(dirname "$0")/../../.." && pwd)
mkdir -p "$out"
[ -d "$out/cell" ] || "$cellmap" -q run "$src/graphs/simulate_cell.yaml" --set frames=144 --out "$out/cell" >/dev/null
# The walk live, without a page (a run's own process, so that the SIGINT reaches it).
follow=(-q live "$src/graphs/cell_live_replay.yaml" --set recording="$out/cell/recording" --no-serve -j2)
# against NAME [--set ...]: NAME's last pass against the batch run of the same frames.
against() {
  local name=$1
  shift
  rm -rf "$out/batch"
  "$cellmap" -q run "$src/graphs/cell_raw_depth.yaml" --set recording="$out/cell/recording" "$@" --out "$out/batch" \
    -j2 >/dev/null 2>&1
  for f in map.pcd workspace.bt workspace.ot robot_pose.yaml zones.scene; do
    cmp -s "$out/$name/$f" "$out/batch/$f" || echo "$name: $f differs from the batch run's"
  done
}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for i in $(seq "$runs"); do
  rm -rf "$out/run$i"
  "$cellmap" "${follow[@]}" --out "$out/run$i" >/dev/null 2>"$out/run$i.err"
  echo "walk $i done, load $(cut -d' ' -f1-3 /proc/loadavg)"
done
for i in $(seq "$ends"); do
  rm -rf "$out/end$i"
  "$cellmap" "${follow[@]}" --out "$out/end$i" >/dev/null 2>"$out/end$i.err" &
  pid=$!
  sleep 20
  kill -INT "$pid"
  wait "$pid"
  echo "end $i done, load $(cut -d' ' -f1-3 /proc/loadavg)"
done
for i in $(seq "$runs"); do against "run$i"; done
for i in $(seq "$ends"); do
  against "end$i" --set frames="$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['frames'])" "$out/end$i/live-report.json")"
done
python3 - "$out" "$runs" "$ends" <<'PY'
import json, sys
out, runs, ends = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def pct(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]
lat, passes = [], []
for i in range(1, runs + 1):
    r = json.load(open(f"{out}/run{i}/live-report.json"))
    lat += r["latency_ms"]
    passes += [p["ms"] for p in r["pass_list"] if p.get("ok")]
    print(f"walk {i}: frames {r['frames']}, integrated {r['integrated']} in {r['rounds']} rounds, passes {r['passes']} "
          f"({r['passes_ok']} ok); last frame {r['latency_ms'][-1]:.0f} ms; fusion median {r['add_ms_median']:.1f} ms, "
          f"p95 {r['add_ms_p95']:.1f} ms")
if lat:
    print(f"frame to workspace over {len(lat)} frames: median {pct(lat, .5):.0f} ms, p95 {pct(lat, .95):.0f} ms; "
          f"passes median {pct(passes, .5):.0f} ms, p95 {pct(passes, .95):.0f} ms")
for i in range(1, ends + 1):
    r = json.load(open(f"{out}/end{i}/live-report.json"))
    print(f"end {i}: frames {r['frames']}, integrated {r['integrated']}, end_to_final_ms {r['end_to_final_ms']:.0f}, "
          f"passes {r['passes']}, abandoned {r['passes_abandoned']}")
PY
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
