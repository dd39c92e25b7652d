#!/usr/bin/env bash
# The robot corpus benchmark (issue 24): every robot x placement x pipeline x seed, through the shipped graphs
# as `cellmap new-cell` writes them, each cell measured against the simulation's truth. Not a test: hours on
# 2 cores for the whole matrix; pick a subset with the variables below.
#   corpus_bench.sh CELLMAP OUT
#   ROBOTS="kr5 iiwa ..." (robots.txt ids; default all)  PLACES="floor table pedestal wall"
#   PIPES="raw mesh frames"  TRIALS=10  FRAMES=30  MESH_ERRORS="0.01 0.02 0.03" (cycled over the matrix's cells)
# Per trial k the seed stands 20 cm off the true base in the direction 36k deg and 20 deg off in yaw, alternately
# + and -. raw: cell_raw_depth.yaml (new-cell --recording); mesh: cell_mesh.yaml (new-cell --mesh); frames: the
# mesh referenced with the recording's frames (cell_mesh_frames.yaml, frame_step 2: new-cell --mesh's cell.yaml
# with its include and inputs changed to that pipeline, as new-cell does not write it yet).
# Writes OUT/trials.tsv (one line a trial) and prints the table: accepted-right, accepted-wrong, refused per
# robot x pipeline; right is <= 5 mm / 0.3 deg (raw, frames) or <= 15 mm / 1.5 deg (mesh) from the truth; 3 sigma
# coverage is the share of accepted trials whose error lies within robot.register's 3 sigma (both parts).
set -euo pipefail
cellmap=$(realpath "$1") out=$(realpath -m "$2")
here=$(cd "$(dirname "$0")" && pwd)
corpus=$here/../test/corpus
robots=${ROBOTS:-$(grep -v '^#' "$corpus/robots.txt" | cut -d'|' -f1 | tr '\n' ' ')}
places=${PLACES:-floor table pedestal wall} pipes=${PIPES:-raw mesh frames}
trials=${TRIALS:-10} frames=${FRAMES:-30} mesh_errors=(${MESH_ERRORS:-0.01 0.02 0.03})
mkdir -p "$out"
tsv=$out/trials.tsv
[ -f "$tsv" ] || printf 'robot\tplacement\tpipeline\ttrial\tmesh_error\texit\terr_mm\terr_deg\tsigma_mm\tsigma_deg\tseconds\treason\n' > "$tsv"

metric() { node -e 'const m=require(process.argv[1]).metrics; const v=m[process.argv[2]]; console.log(v===undefined?"nan":v)' "$1" "$2"; }

all_places=(floor table pedestal wall)
for robot in $robots; do
  ri=$(grep -v '^#' "$corpus/robots.txt" | cut -d'|' -f1 | grep -nx "$robot" | cut -d: -f1)
  for place in $places; do
    # The cell's mesh error by its place in the whole matrix, so a subset or a resumed run gives it the same.
    pi=0; for i in "${!all_places[@]}"; do [ "${all_places[$i]}" = "$place" ] && pi=$i; done
    mesh_error=${mesh_errors[$(((ri * 4 + pi) % ${#mesh_errors[@]}))]}
    for k in $(seq 0 $((trials - 1))); do
      dx=$(awk -v k=$k 'BEGIN { printf "%.4f", 0.2 * cos(k * 36 * atan2(1, 1) / 45) }')
      dy=$(awk -v k=$k 'BEGIN { printf "%.4f", 0.2 * sin(k * 36 * atan2(1, 1) / 45) }')
      dyaw=$(( k % 2 ? -20 : 20 ))
      for pipe in $pipes; do
        grep -q "^$robot	$place	$pipe	$k	" "$tsv" && continue
        cell=$out/$robot-$place-$pipe-$k
        rm -rf "$cell"
        input=recording; [ "$pipe" = raw ] || input=mesh
        # One session per robot and placement (the same seed for every trial and pipeline).
        sim=$out/sessions/$robot-$place
        if [ ! -d "$sim/sim" ]; then bash "$corpus/simulate.sh" "$cellmap" "$robot" "$place" "$sim" "$frames" 1 "$mesh_error" >/dev/null; fi
        mkdir -p "$cell"; ln -s "$sim/sim" "$cell/sim"
        bash "$corpus/cell.sh" "$cellmap" "$robot" "$place" "$cell" "$frames" 1 "$dx" "$dy" "$dyaw" \
          "$mesh_error" "$input" >/dev/null
        if [ "$pipe" = frames ]; then
          sed -i "s|cell_mesh.yaml\"|cell_mesh_frames.yaml\"|; s|^  mesh: \(.*\)$|  mesh: \1\n  recording: \"$sim/sim/recording\"|; s|^      mesh: \"\${mesh}\"|      mesh: \"\${mesh}\"\n      recording: \"\${recording}\"\n      frame_step: 2|" "$cell/cell/cell.yaml"
        fi
        t0=$(date +%s.%N)
        set +e; (cd "$cell" && "$cellmap" -q run check.yaml --out out >run.log 2>&1); rc=$?; set -e
        secs=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
        if [ $rc = 0 ]; then
          r=$cell/out/run-report.json
          printf '%s\t%s\t%s\t%s\t%s\t0\t%.2f\t%.3f\t%.2f\t%.3f\t%s\t\n' "$robot" "$place" "$pipe" "$k" "$mesh_error" \
            "$(metric "$r" referencing.translation_mm)" "$(metric "$r" referencing.rotation_deg)" \
            "$(awk -v s="$(metric "$r" cell/cell/workspace/register.sigma_translation)" 'BEGIN { print 1000 * s }')" \
            "$(metric "$r" cell/cell/workspace/register.sigma_rotation_deg)" "$secs" >> "$tsv"
          [ -n "${KEEP:-}" ] || rm -rf "$cell"
        else
          reason=$(grep -m1 'error' "$cell/run.log" | sed 's/.*): //' | cut -c1-160 | tr '\t' ' ')
          printf '%s\t%s\t%s\t%s\t%s\t%s\tnan\tnan\tnan\tnan\t%s\t%s\n' "$robot" "$place" "$pipe" "$k" "$mesh_error" "$rc" "$secs" "$reason" >> "$tsv"
        fi
      done
    done
  done
done

echo "| robot | pipeline | trials | accepted-right | accepted-wrong | refused | 3σ coverage | worst accepted |"
echo "|---|---|---|---|---|---|---|---|"
awk -F'\t' 'NR > 1 {
    key = $1 "\t" $3; n[key]++
    if ($6 != 0) { refused[key]++; next }
    lim_mm = ($3 == "mesh") ? 15 : 5; lim_deg = ($3 == "mesh") ? 1.5 : 0.3
    if ($7 <= lim_mm && $8 <= lim_deg) right[key]++; else wrong[key]++
    if ($7 <= 3 * $9 && $8 <= 3 * $10) covered[key]++
    acc[key]++; if ($7 > worst_mm[key]) worst_mm[key] = $7; if ($8 > worst_deg[key]) worst_deg[key] = $8
  }
  END {
    for (key in n) {
      split(key, f, "\t")
      printf "| %s | %s | %d | %d | %d | %d | %s | %s |\n", f[1], f[2], n[key], right[key], wrong[key], refused[key],
        acc[key] ? sprintf("%d/%d", covered[key], acc[key]) : "-",
        acc[key] ? sprintf("%.1f mm / %.2f°", worst_mm[key], worst_deg[key]) : "-"
    }
  }' "$tsv" | sort
