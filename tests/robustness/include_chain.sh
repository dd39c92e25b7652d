#!/usr/bin/env bash
# Includes at scale, through the real runner (issue 28):
#  - a chain of 2000 nested includes is refused at the include that goes past the depth limit (64), one located
#    line, exit 2 (before: 54 s and 426 MB, then accepted);
#  - a chain of exactly 64 levels validates;
#  - 2000 includes side by side (one sub-graph each) validate.
# The times are printed, not asserted; the figures are in docs/robustness.md.
#   include_chain.sh CELLMAP SOURCE_DIR
set -euo pipefail
cellmap=$1
src=$2
work=$(mktemp -d /tmp/cellmap-include-chain-XXXXXX)
trap 'rm -rf "$work"' EXIT

chain() {  # chain DIR N: DIR/l0.yaml includes l1.yaml ... l(N-1).yaml, which reads a cloud
  local dir=$1 n=$2
  mkdir -p "$dir"
  for ((k = 0; k < n - 1; ++k)); do
    printf 'cellmap: 1\noutputs: {cloud: next.cloud}\nnodes:\n  - id: next\n    include: l%d.yaml\n' $((k + 1)) > "$dir/l$k.yaml"
  done
  printf 'cellmap: 1\noutputs: {cloud: read.cloud}\nnodes:\n  - {id: read, type: io.read_cloud, params: {path: %s}}\n' \
    "$src/tests/data/cube.xyz" > "$dir/l$((n - 1)).yaml"
}

timed() {  # timed LABEL CMD...: runs CMD, keeps its output in $out and status in $rc, prints the time
  local label=$1; shift
  local t0; t0=$(date +%s%N)
  set +e; out=$("$@" 2>&1); rc=$?; set -e
  echo "$label: exit $rc in $(( ($(date +%s%N) - t0) / 1000000 )) ms"
}

chain "$work/deep" 2000
timed "2000 nested includes" "$cellmap" validate "$work/deep/l0.yaml"
echo "$out"
[ $rc -eq 2 ]
expect="$work/deep/l63.yaml:5:14: error: includes nest deeper than 64 levels (the include depth limit): a runaway or generated chain of includes"
grep -qxF "$expect" <<<"$out" || { echo "expected the line: $expect"; exit 1; }

chain "$work/limit" 64
timed "64 nested includes" "$cellmap" validate "$work/limit/l0.yaml"
[ $rc -eq 0 ] && [ "$out" = "$work/limit/l0.yaml: ok, 1 nodes" ] || { echo "$out"; exit 1; }

mkdir -p "$work/wide"
printf 'cellmap: 1\noutputs: {cloud: read.cloud}\nnodes:\n  - {id: read, type: io.read_cloud, params: {path: %s}}\n' \
  "$src/tests/data/cube.xyz" > "$work/wide/sub.yaml"
{
  echo "cellmap: 1"
  echo "nodes:"
  for ((i = 0; i < 2000; ++i)); do echo "  - {id: s$i, include: sub.yaml}"; done
} > "$work/wide/root.yaml"
timed "2000 includes side by side" "$cellmap" validate "$work/wide/root.yaml"
[ $rc -eq 0 ] && [ "$out" = "$work/wide/root.yaml: ok, 2000 nodes" ] || { echo "$out"; exit 1; }
