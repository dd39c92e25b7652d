#!/usr/bin/env bash
# The fixture checker refuses what it does not know: every fixture here holds one mistake (a misspelled key or
# comparator, a metric the run does not produce, a bound too loose to fail or without its measured value, a
# figure that drifted, a file that lacks what it must hold) and must FAIL with exactly the reason in its
# "# expect:" line. good.fixture.yaml uses every check and must PASS. Usage: check_refusals.sh RUNNER
set -uo pipefail
runner=$1
cd "$(dirname "$0")"
bad=0 n=0
for f in *.fixture.yaml; do
  n=$((n + 1))
  want=$(sed -n 's/^# expect: //p' "$f")
  out=$("$runner" check "$f" 2>&1); rc=$?
  line=$(grep -m1 -E '^(PASS|FAIL) ' <<<"$out")
  if [ -z "$want" ]; then
    [ $rc -eq 0 ] && [[ $line == PASS* ]] && continue
    echo "$f: expected PASS, got (exit $rc): $out"; bad=$((bad + 1)); continue
  fi
  got=${line#FAIL "$f" (*s): }
  if [ $rc -ne 1 ] || [[ $line != FAIL* ]] || [ "$got" != "$want" ]; then
    printf '%s: expected FAIL with\n  %s\ngot (exit %d)\n  %s\n' "$f" "$want" "$rc" "$got"; bad=$((bad + 1))
  fi
done
echo "$((n - bad)) passed, $bad failed"
[ $bad -eq 0 ]
