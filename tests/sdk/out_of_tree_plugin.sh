#!/usr/bin/env bash
# Installs the SDK from the build tree into a temporary prefix, builds docs/example-plugin against it as a third
# party would, runs a graph that mixes the example node with the project's own io plugin, and serves a graph of
# its zones-file reader (serve_roles.sh). With `pcl` as the third argument it does the same for
# docs/example-pcl-plugin, which wraps pcl::ConditionalRemoval through the SDK's optional cellmap/pcl.hpp, as a
# third party who already uses PCL would.
set -euo pipefail
build_dir=$1
src_dir=$2
with_pcl=${3:-}
work=$(mktemp -d /tmp/cellmap-sdk-test-XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$src_dir/docs/example-plugin" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
runner="$work/prefix/bin/cellmap"
export CELLMAP_PLUGIN_PATH="$work/build/plugins"
listing=$("$runner" plugins)
grep -q '^example.translate ' <<<"$listing" || { echo "FAIL: installed runner does not list example.translate"; exit 1; }
"$runner" check "$src_dir/docs/example-plugin/test"
# Its zones-file reader is edited by `cellmap serve` as the project's own is: found by its editor role.
"$src_dir/tests/sdk/serve_roles.sh" "$runner" "$src_dir" "$work"

# A plugin built another way (debug) is refused before anything in it runs, naming both fingerprints.
cmake -S "$src_dir/docs/example-plugin" -B "$work/debug" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Debug >/dev/null
cmake --build "$work/debug" >/dev/null
msg=$(CELLMAP_PLUGIN_PATH="$work/debug/plugins" "$runner" plugins 2>&1 >/dev/null)
echo "$msg" | grep -q "build fingerprint mismatch: plugin '.*; debug', runner '.*; release'" ||
  { echo "FAIL: debug plugin not refused with both fingerprints: $msg"; exit 1; }
# A library the loader cannot open is reported with the loader's own reason.
mkdir -p "$work/broken" && head -c 4096 /dev/zero | tr "\0" x > "$work/broken/libcellmap_broken.so"
msg=$(CELLMAP_PLUGIN_PATH="$work/broken" "$runner" plugins 2>&1 >/dev/null)
echo "$msg" | grep -q "libcellmap_broken.so not loaded: dlopen failed: .*libcellmap_broken.so: invalid ELF header" ||
  { echo "FAIL: dlerror not shown: $msg"; exit 1; }
if [ "$with_pcl" = pcl ]; then
  cmake -S "$src_dir/docs/example-pcl-plugin" -B "$work/pcl" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/pcl.log" 2>&1 &&
    cmake --build "$work/pcl" >>"$work/pcl.log" 2>&1 || { cat "$work/pcl.log"; echo "FAIL: the PCL example plugin did not build"; exit 1; }
  listing=$(CELLMAP_PLUGIN_PATH="$work/pcl/plugins" "$runner" plugins)
  grep -q '^example_pcl.keep_between ' <<<"$listing" || { echo "FAIL: the installed runner does not list example_pcl.keep_between"; exit 1; }
  CELLMAP_PLUGIN_PATH="$work/pcl/plugins" "$runner" check "$src_dir/docs/example-pcl-plugin/test"
  echo "PCL example plugin: built against the installed SDK with cellmap/pcl.hpp, loaded, its fixtures pass"
fi
echo "out-of-tree plugin: built, loaded, ran; mismatched and broken libraries refused with their reasons"
