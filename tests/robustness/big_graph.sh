#!/usr/bin/env bash
# Writes a graph of N nodes (one reader and a chain of N-1 transforms, every parameter set) and validates it
# with the real runner: it must validate (exit 0, "ok, N nodes"). The time it takes is printed, not asserted;
# the figure is in docs/robustness.md.
#   big_graph.sh CELLMAP SOURCE_DIR [N]
set -euo pipefail
cellmap=$1
src=$2
n=${3:-10000}
work=$(mktemp -d /tmp/cellmap-big-graph-XXXXXX)
trap 'rm -rf "$work"' EXIT
{
  echo "cellmap: 1"
  echo "params: {step: 0.001}"
  echo "nodes:"
  echo "  - {id: n0, type: io.read_cloud, params: {path: $src/tests/data/cube.xyz}}"
  for ((i = 1; i < n; ++i)); do
    echo "  - {id: n$i, type: filter.transform, inputs: {cloud: n$((i - 1)).cloud}, params: {translation: [\"\${step}\", 0, 0]}}"
  done
} > "$work/big.yaml"
t0=$(date +%s%N)
msg=$("$cellmap" validate "$work/big.yaml" 2>&1)
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
echo "$msg"
echo "validated $n nodes in $ms ms"
[ "$msg" = "$work/big.yaml: ok, $n nodes" ]
