# Sourced by the tests that run `cellmap live` through the real runner (plugins/hl2ss/test/live.sh,
# plugins/mapping/test/live_replay.sh), which set $cellmap (the runner) and $tmp (their scratch folder) first.
fail() { echo "FAIL: $*"; exit 1; }
# same_files NAME BATCH FILES...: each of FILES is byte-equal in $tmp/NAME (the live run's) and BATCH (its batch twin's).
same_files() {
  local name=$1 batch=$2
  shift 2
  for f in "$@"; do
    cmp -s "$tmp/$name/$f" "$batch/$f" || fail "$name: $f of the live run differs from the batch run's"
  done
}
# check NAME PY: asserts PY on $tmp/NAME's live-report.json (r) and its last pass's run-report.json metrics (m).
check() {
  python3 - "$tmp/$1/live-report.json" "$tmp/$1/run-report.json" "$2" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); m = json.load(open(sys.argv[2]))["metrics"]
ok = eval(sys.argv[3])
print(f"{'ok' if ok else 'FAIL'} {sys.argv[3]}: frames {r['frames']}, integrated {r['integrated']} in {r['rounds']} "
      f"rounds, passes {r['passes']} ({r['passes_ok']} ok), latency median {r['latency_ms_median']:.0f} ms, "
      f"p95 {r['latency_ms_p95']:.0f} ms")
sys.exit(0 if ok else 1)
PY
}
# refuse WHAT STATUS LINE ARGS...: `cellmap live ARGS... --no-serve` exits with STATUS, LINE is one whole line of
# its stderr, and it writes nothing.
refuse() {
  local what=$1 status=$2 line=$3 rc=0
  shift 3
  rm -rf "$tmp/refused"
  timeout 60 "$cellmap" live "$@" --no-serve --out "$tmp/refused" >/dev/null 2>"$tmp/refused.err" || rc=$?
  [ "$rc" = "$status" ] || { cat "$tmp/refused.err"; fail "$what: exit $rc, expected $status"; }
  grep -qxF -- "$line" "$tmp/refused.err" || { cat "$tmp/refused.err"; fail "$what: no line '$line'"; }
  [ -z "$(ls -A "$tmp/refused" 2>/dev/null)" ] || fail "$what: wrote $(ls "$tmp/refused")"
  echo "ok $what: exit $status, '$line'"
}
