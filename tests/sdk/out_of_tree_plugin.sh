#!/usr/bin/env bash
# Installs the SDK from the build tree into a temporary prefix, builds docs/example-plugin against it as a third
# party would, and runs a graph that mixes the example node with the project's own io plugin.
set -euo pipefail
build_dir=$1
src_dir=$2
work=$(mktemp -d /tmp/cellmap-sdk-test-XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$src_dir/docs/example-plugin" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
runner="$work/prefix/bin/cellmap"
export CELLMAP_PLUGIN_PATH="$work/build/plugins"
"$runner" plugins | grep -q '^example.translate ' || { echo "FAIL: installed runner does not list example.translate"; exit 1; }
"$runner" check "$src_dir/docs/example-plugin/test"
