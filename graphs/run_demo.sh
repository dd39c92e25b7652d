#!/usr/bin/env bash
# Runs the demo's graphs in order: generate a cell, map it both ways (and the mesh referenced with depth frames), report. Usage: run_demo.sh CELLMAP OUT [FRAMES]
set -euo pipefail
cellmap=$1
out=$(realpath -m "$2")
frames=${3:-90}
here=$(cd "$(dirname "$0")" && pwd)
"$cellmap" -q run "$here/simulate_cell.yaml" --set frames="$frames" --out "$out/cell"
"$cellmap" -q run "$here/experiments/raw_depth_vs_truth.yaml" --set cell="$out/cell" --out "$out/raw_depth"
"$cellmap" -q run "$here/experiments/mesh_vs_truth.yaml" --set cell="$out/cell" --out "$out/mesh"
# The mesh referenced with 30 of the frames (all of a shorter walk).
"$cellmap" -q run "$here/experiments/mesh_frames_vs_truth.yaml" --set cell="$out/cell" --set frame_step=$(( frames >= 60 ? frames / 30 : 1 )) \
  --out "$out/mesh_frames"
"$cellmap" -q run "$here/experiments/report.yaml" --set runs="$out" --out "$out"
