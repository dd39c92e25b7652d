#!/usr/bin/env bash
# Every parameter table a README marks with <!-- cellmap describe --markdown TYPE --> ... <!-- end --> must be
# exactly what `cellmap describe --markdown TYPE` prints: the README shows the code's spec, never a hand copy.
# To refresh one: paste the command's output between the markers.
set -euo pipefail
runner=$1
src=$2
checked=0
for readme in "$src"/plugins/*/README.md "$src"/docs/*.md; do
  while IFS= read -r type; do
    want=$("$runner" describe --markdown "$type")
    got=$(awk -v t="<!-- cellmap describe --markdown $type -->" '$0 == t {on = 1; next} /^<!-- end -->$/ {on = 0} on' "$readme")
    if [ "$want" != "$got" ]; then
      echo "FAIL: ${readme#$src/}: the table of $type differs from \`cellmap describe --markdown $type\`:"
      diff <(echo "$got") <(echo "$want") || true
      exit 1
    fi
    checked=$((checked + 1))
  done < <(sed -n 's/^<!-- cellmap describe --markdown \([a-z0-9_.]*\) -->$/\1/p' "$readme")
done
[ "$checked" -gt 0 ] || { echo "FAIL: no README marks a generated table"; exit 1; }
echo "parameter tables: $checked README tables match cellmap describe --markdown"
