#!/usr/bin/env bash
# The repository stands alone: no build file, test, graph, script or doc may reach a folder beside the checkout
# (the data and notes folder that sits next to a developer's clone). Usage: no_outside_paths.sh SOURCE_DIR
set -euo pipefail
src=$1
# Built from parts so that this file does not match itself.
pattern="\.\./sha""red|sha""red/data"
hits=$(cd "$src" && grep -rInE "$pattern" --exclude-dir=.git --exclude-dir='build*' --exclude-dir=cellmap-out \
  --exclude-dir=node_modules . || true)
if [ -n "$hits" ]; then
  echo "FAIL: these lines reach outside the repository; move what they read into tests/data (see its README):"
  echo "$hits"
  exit 1
fi
echo "no path outside the repository in $(cd "$src" && git ls-files 2>/dev/null | wc -l) tracked files"
