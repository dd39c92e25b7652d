#!/usr/bin/env bash
# Kills `cellmap run` with SIGKILL at 20 moments spread from its first node to its last write, over the
# outputs of an earlier run of the same graph (another seed). After every kill each output is whole and, once
# `cellmap recover` has rolled back a half-done commit, every earlier output is byte-identical and nothing of the
# killed run is left. A kill after the commit point leaves the replacing run's outputs, all of them.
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
  journal=$(cd "$out" && find . -maxdepth 1 -name ".cellmap-commit-$pid.journal" | wc -l)
  # Before any recovery: every output is whole, the earlier file or the replacing run's, and anything beside the
  # outputs is named for the sweep: .<name>.cellmap-<pid>-<n>.tmp, .<name>.cellmap-bak-<pid>, the commit journal
  # (or the journal still being written, under .tmp: then no output has been touched).
  now=$(sums 2>/dev/null) || now=""
  while read -r sum name; do
    [ -z "$name" ] && continue
    grep -qx "$sum  $name" <<<"$earlier" && continue
    grep -qx "$sum  $name" <<<"$newer" && continue
    [ "$name" = run-report.json ] && [ "$(tail -c 2 "$out/$name" | head -c 1)" = "}" ] && continue
    why="$why $name is neither the earlier file nor the replacing run's"
  done <<<"$now"
  while read -r f; do
    case "$f" in
      ./cloud_ascii.pcd|./cloud_binary.pcd|./cloud.ply|./nested/cloud.xyz|./voxel.pcd|./run-report.json) ;;
      */.*.cellmap-"$pid"-*.tmp|*/.*.cellmap-bak-"$pid"|./.cellmap-commit-"$pid".journal|./.cellmap-commit-"$pid".journal.tmp) ;;
      *) why="$why unexpected file $f" ;;
    esac
  done < <(cd "$out" && find . -type f | sort)
  left=$(cd "$out" && find . -name "*.cellmap-*$pid*" | wc -l)
  # The report is put in place last: a new report and no journal means the kill came after the commit point,
  # before the exit. Then every data output must be the replacing run's.
  committed=0
  if [ "$journal" -eq 0 ] && [ -n "$now" ] && ! grep -q " run-report.json$" <<<"$(grep -xF -f <(echo "$earlier") <<<"$now")"; then
    committed=1
    [ "$(data_sums)" = "$newer" ] || why="$why the new report is in place beside earlier data outputs"
  fi
  if [ -n "$why" ]; then
    echo "kill $k at $delay_ms ms: FAIL:$why"
    continue
  fi
  # `cellmap recover` (which every run does first for its --out) rolls a half-done commit back and removes the
  # dead run's files: then the folder is the earlier outputs, byte for byte, and nothing else.
  "$cellmap" recover "$out" 2>"$work/recover.err" || { echo "kill $k: FAIL: recover: $(cat "$work/recover.err")"; continue; }
  remain=$(cd "$out" && find . -name ".*cellmap-*" | wc -l)
  if [ "$remain" -ne 0 ]; then
    echo "kill $k at $delay_ms ms: FAIL: $remain files of the killed run left after recover"
    continue
  fi
  if [ "$committed" -eq 1 ]; then
    echo "kill $k at $delay_ms ms: after the commit point, before the exit: every output is the replacing run's"
    "$cellmap" run "$graph" --set seed=1 --out "$out" >/dev/null 2>&1
    earlier=$(sums)
    [ "$(data_sums)" = "$earlier_data" ] || { echo "kill $k: FAIL: the seed-1 rerun did not reproduce the earlier outputs"; continue; }
  elif [ "$(sums)" != "$earlier" ]; then
    echo "kill $k at $delay_ms ms: FAIL: after recover the outputs are not the earlier ones"
    continue
  elif [ "$journal" -eq 1 ]; then
    echo "kill $k at $delay_ms ms: inside the commit: rolled back to the earlier outputs, $left files of the killed run removed"
    in_commit=$((in_commit + 1))
  else
    echo "kill $k at $delay_ms ms: earlier outputs intact, $left files of the killed run removed"
  fi
  passed=$((passed + 1))
done
echo "$passed of $kills kills passed ($in_commit of them inside the commit, rolled back)"
[ "$passed" -eq "$kills" ]
