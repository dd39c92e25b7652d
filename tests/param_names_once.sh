#!/usr/bin/env bash
# Parameters are declared once (cellmap/bind.hpp): in every plugin and example source, a parameter's name is
# written in its declaration only. Nothing reads a parameter by name (Params::get/has), builds a ParamSpec by
# hand, takes Params in a constructor, or throws a ParamError naming one (a check() on the declaration does
# that), and no name is declared twice in a file. A metric or a port may share a parameter's name.
set -euo pipefail
root=$1
fail=0
cd "$root"
for f in plugins/*/src/*.cpp plugins/*/src/*.hpp docs/example-plugin/src/*.cpp docs/example-pcl-plugin/src/*.cpp; do
  if grep -nE '\bp\.get(_optional)?<|\bp\.has\(|ParamSpec::|\(const (cellmap::)?Params& p\)|ParamError\("' "$f"; then
    echo "FAIL: $f names a parameter outside its declaration"
    fail=1
  fi
  dups=$(grep -oE '\bb\.(boolean|integer|real|string|choice|input_path|output_path|vector|string_list|real_map|string_map)\("[a-z0-9_]+"' "$f" |
         sed -E 's/.*\("([a-z0-9_]+)"/\1/' | sort | uniq -d || true)
  if [ -n "$dups" ]; then
    echo "FAIL: $f declares twice: $dups"
    fail=1
  fi
done
[ $fail = 0 ] && echo "every parameter is named once, in its declaration"
exit $fail
