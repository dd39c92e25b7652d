#!/usr/bin/env bash
# Kills `cellmap run` with SIGKILL at 20 moments spread from its first node to its last write, over the
# outputs of an earlier run of the same graph (another seed). After every kill: each earlier output is
# byte-identical, nothing else sits under an output name, and the next run removes the dead run's temp files.
#   sigkill.sh CELLMAP SOURCE_DIR [KILLS]
set -euo pipefail
cellmap=$1
src=$2
kills=${3:-20}
graph="$src/tests/robustness/sigkill_outputs.yaml"
work=$(mktemp -d /tmp/cellmap-sigkill-XXXXXX)
trap 'rm -rf "$work"' EXIT
out="$work/out"
outputs=(cloud_ascii.pcd cloud_binary.pcd cloud.ply nested/cloud.xyz voxel.pcd run-report.json)

sums() { (cd "$out" && sha256sum "${outputs[@]}"); }
# The report holds timings: a rerun reproduces every output but it.
data_sums() { sums | grep -v ' run-report.json$'; }

"$cellmap" run "$graph" --set seed=1 --out "$out" >/dev/null 2>"$work/first.err" ||
  { cat "$work/first.err"; echo "FAIL: the earlier run did not succeed"; exit 1; }
earlier=$(sums)
earlier_data=$(data_sums)
bytes=$(du -sb "$out" | cut -f1)

# How long a run that replaces them takes, measured here (the machine may be loaded): the kills spread over it.
t0=$(date +%s%N)
"$cellmap" run "$graph" --set seed=2 --out "$work/timing" >/dev/null 2>&1
t_run=$(( ($(date +%s%N) - t0) / 1000000 ))
# What the replacing run writes, to recognise an output a kill inside the final renames left already replaced.
newer=$(cd "$work/timing" && sha256sum "${outputs[@]}" | grep -v ' run-report.json$')
rm -rf "$work/timing"
echo "earlier outputs: ${#outputs[@]} files, $bytes bytes; a replacing run takes $t_run ms"

passed=0
in_commit=0
attempts=0
for ((k = 1; k <= kills; ++k)); do
  attempts=$((attempts + 1))
  [ "$attempts" -gt $((kills * 3)) ] && { echo "FAIL: too many runs finished before their kill"; exit 1; }
  # Moments from 3% to 97% of the run: graph loading and the first node up to the writers' last bytes.
  delay_ms=$(( t_run * (3 + (94 * (k - 1)) / (kills - 1)) / 100 ))
  "$cellmap" run "$graph" --set seed=2 --out "$out" >/dev/null 2>&1 &
  pid=$!
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  if ! kill -KILL "$pid" 2>/dev/null; then
    wait "$pid" || true
    # Faster than measured (the machine got less loaded): put the earlier outputs back, aim earlier, retry.
    echo "kill $k at $delay_ms ms: the run had already finished; retried earlier"
    "$cellmap" run "$graph" --set seed=1 --out "$out" >/dev/null 2>&1
    earlier=$(sums)
    t_run=$((t_run * 8 / 10))
    k=$((k - 1))
    continue
  fi
  wait "$pid" 2>/dev/null || true
  why=""
  now=$(sums 2>/dev/null) || why="an output is missing"
  # A kill inside the final renames (the commit) leaves some outputs replaced, each whole: every output must be
  # the earlier file or the replacing run's, byte for byte; anything else is a half-written or foreign file.
  # The report is committed last, so a new report means the kill came after the whole commit, before the exit:
  # then every data output must be the replacing run's, and the report a whole one (it ends with its closing brace).
  replaced=0
  report_new=0
  if [ -z "$why" ] && [ "$now" != "$earlier" ]; then
    while read -r sum name; do
      if grep -qx "$sum  $name" <<<"$earlier"; then continue; fi
      if grep -qx "$sum  $name" <<<"$newer"; then replaced=$((replaced + 1)); continue; fi
      if [ "$name" = run-report.json ] && [ "$(tail -c 2 "$out/$name" | head -c 1)" = "}" ]; then report_new=1; continue; fi
      why="$why $name is neither the earlier file nor the replacing run's"
    done <<<"$now"
    if [ "$report_new" -eq 1 ] && [ "$replaced" -ne $((${#outputs[@]} - 1)) ]; then
      why="$why the new run-report.json is in place while $replaced of $((${#outputs[@]} - 1)) data outputs are"
    fi
  fi
  # Anything beside the outputs must be a temp file named for the staging sweep: .<name>.cellmap-<pid>-<n>.tmp
  while read -r f; do
    case "$f" in
      ./cloud_ascii.pcd|./cloud_binary.pcd|./cloud.ply|./nested/cloud.xyz|./voxel.pcd|./run-report.json) ;;
      */.*.cellmap-"$pid"-*.tmp) ;;
      *) why="$why unexpected file $f" ;;
    esac
  done < <(cd "$out" && find . -type f | sort)
  left=$(cd "$out" && find . -name "*.cellmap-$pid-*" | wc -l)
  if [ -n "$why" ]; then
    echo "kill $k at $delay_ms ms: FAIL: $why"
    continue
  fi
  # The next run over the same folder sweeps the dead run's temp files away; with the earlier seed it writes
  # the earlier outputs again, byte for byte.
  "$cellmap" run "$graph" --set seed=1 --out "$out" >/dev/null 2>&1
  remain=$(cd "$out" && find . -name "*.cellmap-$pid-*" | wc -l)
  if [ "$remain" -ne 0 ]; then
    echo "kill $k at $delay_ms ms: FAIL: $remain temp files of the killed run left after the next run"
    continue
  fi
  if [ "$(data_sums)" != "$earlier_data" ]; then
    echo "kill $k at $delay_ms ms: FAIL: the seed-1 rerun did not reproduce the earlier outputs"
    continue
  fi
  earlier=$(sums)
  if [ "$report_new" -eq 1 ]; then
    echo "kill $k at $delay_ms ms: after the whole commit, before the exit: every output is the replacing run's"
    in_commit=$((in_commit + 1))
  elif [ "$replaced" -gt 0 ]; then
    echo "kill $k at $delay_ms ms: inside the commit: $replaced outputs already replaced, the rest earlier, each whole"
    in_commit=$((in_commit + 1))
  else
    echo "kill $k at $delay_ms ms: earlier outputs intact, $left temp files left, removed by the next run"
  fi
  passed=$((passed + 1))
done
echo "$passed of $kills kills passed ($in_commit of them inside the final renames)"
[ "$passed" -eq "$kills" ]
