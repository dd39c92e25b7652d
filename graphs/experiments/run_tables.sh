#!/usr/bin/env bash
# Rebuilds the paper's Tables III/IV (raw depth: per-frame ICP on/off x MLS+planes on/off) and Table V
# (false positive/negative voxels of the cuboid over 12 simulated sessions, with and without padding) on
# simulated cells, then writes report.md beside the paper's figures. Usage: run_tables.sh CELLMAP OUT [SEEDS]
set -euo pipefail
cellmap=$1
out=$(realpath -m "$2")
seeds=${3:-12}
here=$(cd "$(dirname "$0")" && pwd)
graphs=$(dirname "$here")
run() { "$cellmap" -q run "$@" >/dev/null; }
run "$graphs/simulate_cell.yaml" --out "$out/cell"
runs="{"
for icp in false true; do
  for clean in basic full; do
    sub=$([ $clean = full ] && echo clean.yaml || echo clean_basic.yaml)
    name="icp_${icp}_${clean}"
    run "$here/raw_depth_vs_truth.yaml" --set cell="$out/cell" --set icp=$icp --set clean="$graphs/common/$sub" --out "$out/$name"
    label="ICP $([ $icp = true ] && echo on || echo off), $([ $clean = full ] && echo post-processed || echo raw)"
    runs+="\"$label\": \"$out/$name/run-report.json\", "
    echo "tables: $label done"
  done
done
for s in $(seq 1 "$seeds"); do
  run "$graphs/simulate_cell.yaml" --set seed="$s" --set frames=45 --out "$out/cell_$s"
  run "$here/mesh_vs_truth.yaml" --set cell="$out/cell_$s" --out "$out/mesh_$s"
  runs+="\"seed $(printf %02d "$s") (mesh)\": \"$out/mesh_$s/run-report.json\", "
  echo "tables: seed $s done"
done
runs="${runs%, }}"
cat > "$out/tables.yaml" <<YAML
cellmap: 1
description: Report over the runs of run_tables.sh
nodes:
  - id: report
    type: eval.report
    params:
      group: seed
      runs: $runs
YAML
run "$out/tables.yaml" --out "$out"
echo "tables: $out/report.md"
