#!/usr/bin/env bash
# The runner finds what it needs through the registry and the editor roles (cellmap/roles.hpp): no file of
# runner/ (its C++, the page's JavaScript and HTML; comments too) names a plugin's node type. The types are the
# registry's own (`cellmap plugins`), so a node type added later is checked as well. Each hit is file:line.
#   runner_names_no_plugin.sh CELLMAP SOURCE_DIR
set -euo pipefail
cellmap=$1
root=$2
types=$("$cellmap" plugins | awk '/^[a-z][a-z0-9_]*\.[a-z][a-z0-9_]* /{print $1}')
[ -n "$types" ] || { echo "FAIL: cellmap plugins lists no node type"; exit 1; }
pattern=$(printf '%s\n' $types | sed 's/\./\\./' | paste -sd'|')
cd "$root"
hits=$(grep -rnwE --exclude-dir=node_modules --include='*.cpp' --include='*.hpp' --include='*.js' --include='*.mjs' \
  --include='*.html' "$pattern" runner || true)
if [ -n "$hits" ]; then
  echo "$hits"
  echo "FAIL: runner/ names a plugin's node type ($(wc -l <<<"$hits") lines above); find it by its role instead"
  exit 1
fi
echo "runner/ names none of the $(wc -w <<<"$types") registered node types"
