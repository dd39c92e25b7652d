#!/usr/bin/env bash
# The robot corpus benchmark (issue 24): every robot x placement x pipeline x seed, through the shipped graphs
# as `cellmap new-cell` writes them, each cell measured against the simulation's truth. Not a test: hours on
# 2 cores for the whole matrix; pick a subset with the variables below.
#   corpus_bench.sh CELLMAP OUT
#   ROBOTS="kr5 iiwa ..." (robots.txt ids; default all)  PLACES="floor table pedestal wall"
#   PIPES="raw mesh frames"  TRIALS=10  FRAMES=30  MESH_ERRORS="0.01 0.02 0.03" (cycled over the matrix's cells)
#   BIAS_FORMS="radial" (sim.cell's range-bias forms, cycled over the cells as the mesh errors are: e.g.
#   "table1 smooth rows"; a session already in OUT/sessions keeps the form it was made with)
#   WALK_SEED=1: sim.cell's seed for the sessions made (the walk, its pose drift, the noise)
#   SIM_SET="walk_radius=1.2": simulate.yaml's params for the sessions made (test/corpus/simulate.sh: other walks,
#   sensors and tracking than the corpus's)
#   SEED_M=0.2 SEED_DEG=20: how far the seed stands off the true base (m) and off its yaw (deg)
#   TABLE_ONLY=1: print the table of what OUT/trials.tsv holds, run nothing
#   CELL_PARAMS="icp: true": lines added to the params of the shipped graph each new cell includes (a variant
#   of the pipeline, measured as a user would set it in cell.yaml; use a new OUT per variant)
# Per trial k the seed stands SEED_M (20 cm) off the true base in the direction 36k deg and SEED_DEG (20 deg) off
# in yaw, alternately + and -. raw: cell_raw_depth.yaml (new-cell --recording); mesh: cell_mesh.yaml (new-cell
# --mesh); frames: the mesh referenced with the recording's frames (cell_mesh_frames.yaml: new-cell --mesh
# --recording).
# Writes OUT/trials.tsv (one line a trial) and prints the table: accepted-right, accepted-wrong, refused per
# robot x placement x pipeline; right is <= 5 mm / 0.3 deg from the truth (raw, frames), or <= 15 mm / 1.5 deg
# from the pose the mesh itself shows (mesh: "vs map", below); 3 sigma coverage is the share of accepted trials
# whose error against the truth lies within robot.register's 3 sigma (both parts); inside is the most leaves of
# the padded map inside the robot's true shapes (eval.voxels robot_inside) in any accepted trial.
# vs map: a spatial mesh carries its own error field, so no registration on it can find the truth closer than
# the pose at which the true robot shape fits that mesh best. That pose is found once per session by the same
# shipped cell with its seed on the truth (OUT/vsmap/); a mesh trial is judged against it, and against the
# truth when that fit was refused (then the vs columns are nan).
set -euo pipefail
cellmap=$(realpath "$1") out=$(realpath -m "$2")
here=$(cd "$(dirname "$0")" && pwd)
corpus=$here/../test/corpus
robots=${ROBOTS:-$(grep -v '^#' "$corpus/robots.txt" | cut -d'|' -f1 | tr '\n' ' ')}
places=${PLACES:-floor table pedestal wall} pipes=${PIPES:-raw mesh frames}
trials=${TRIALS:-10} frames=${FRAMES:-30} mesh_errors=(${MESH_ERRORS:-0.01 0.02 0.03}) bias_forms=(${BIAS_FORMS:-radial})
seed_m=${SEED_M:-0.2} seed_deg=${SEED_DEG:-20}
mkdir -p "$out"
tsv=$out/trials.tsv
header='robot\tplacement\tpipeline\ttrial\tmesh_error\texit\terr_mm\terr_deg\tsigma_mm\tsigma_deg\tseconds\tvs_mm\tvs_deg\tinside\treason'
[ -f "$tsv" ] && [ "$(head -1 "$tsv")" != "$(printf "$header")" ] && {
  echo "corpus_bench.sh: $tsv has other columns (an older run's): use a new OUT" >&2; exit 2; }
[ -f "$tsv" ] || printf "$header\n" > "$tsv"

metric() { node -e 'const m=require(process.argv[1]).metrics; const v=m[process.argv[2]]; console.log(v===undefined?"nan":v)' "$1" "$2"; }

all_places=(floor table pedestal wall)
[ -n "${TABLE_ONLY:-}" ] && robots=""
for robot in $robots; do
  ri=$(grep -v '^#' "$corpus/robots.txt" | cut -d'|' -f1 | grep -nx "$robot" | cut -d: -f1)
  for place in $places; do
    # The cell's mesh error by its place in the whole matrix, so a subset or a resumed run gives it the same.
    pi=0; for i in "${!all_places[@]}"; do [ "${all_places[$i]}" = "$place" ] && pi=$i; done
    mesh_error=${mesh_errors[$(((ri * 4 + pi) % ${#mesh_errors[@]}))]}
    bias_form=${bias_forms[$(((ri * 4 + pi) % ${#bias_forms[@]}))]}
    for k in $(seq 0 $((trials - 1))); do
      dx=$(awk -v k=$k -v m="$seed_m" 'BEGIN { printf "%.4f", m * cos(k * 36 * atan2(1, 1) / 45) }')
      dy=$(awk -v k=$k -v m="$seed_m" 'BEGIN { printf "%.4f", m * sin(k * 36 * atan2(1, 1) / 45) }')
      dyaw=$(awk -v k=$k -v d="$seed_deg" 'BEGIN { printf "%g", k % 2 ? -d : d }')
      for pipe in $pipes; do
        grep -q "^$robot	$place	$pipe	$k	" "$tsv" && continue
        cell=$out/$robot-$place-$pipe-$k
        rm -rf "$cell"
        input=recording; [ "$pipe" = mesh ] && input=mesh; [ "$pipe" = frames ] && input=frames
        # One session per robot and placement (the same seed for every trial and pipeline).
        sim=$out/sessions/$robot-$place
        if [ ! -d "$sim/sim" ]; then bash "$corpus/simulate.sh" "$cellmap" "$robot" "$place" "$sim" "$frames" "${WALK_SEED:-1}" "$mesh_error" "$bias_form" >/dev/null; fi
        vsmap=$sim/vsmap_pose.yaml
        if [ "$pipe" = mesh ] && [ ! -f "$vsmap" ] && [ ! -f "$sim/vsmap_refused" ]; then
          v=$out/vsmap/$robot-$place
          rm -rf "$v"; mkdir -p "$v"; ln -s "$sim/sim" "$v/sim"
          bash "$corpus/cell.sh" "$cellmap" "$robot" "$place" "$v" "$frames" 1 0 0 0 "$mesh_error" mesh >/dev/null
          if (cd "$v" && "$cellmap" -q run check.yaml --out out >run.log 2>&1); then
            # robot.write_pose's base -> map matrix as the top-level `matrix` eval.referencing's truth_file reads.
            awk '/^pose:/ { p = 1; next } p && /^  matrix:/ { print "matrix:"; m = 1; next }
                 m && /^    - \[/ { sub(/^  /, ""); print; if (++r == 4) exit }' "$v/out/robot_pose.yaml" > "$vsmap.tmp"
            mv "$vsmap.tmp" "$vsmap"
          else
            grep -m1 'error' "$v/run.log" > "$sim/vsmap_refused" || echo refused > "$sim/vsmap_refused"
          fi
        fi
        mkdir -p "$cell"; ln -s "$sim/sim" "$cell/sim"
        bash "$corpus/cell.sh" "$cellmap" "$robot" "$place" "$cell" "$frames" 1 "$dx" "$dy" "$dyaw" \
          "$mesh_error" "$input" >/dev/null
        if [ -n "${CELL_PARAMS:-}" ]; then
          while IFS= read -r line; do
            [ -n "$line" ] && sed -i "/^    params:\$/a\\      $line" "$cell/cell/cell.yaml"
          done <<<"$CELL_PARAMS"
        fi
        if [ "$pipe" = mesh ] && [ -f "$vsmap" ]; then
          cat >> "$cell/check.yaml" <<YAML
  - id: vs_map
    type: eval.referencing
    inputs: {transform: cell.transform}
    params: {truth_file: $vsmap, invert: true}
YAML
        fi
        t0=$(date +%s.%N)
        set +e; (cd "$cell" && "$cellmap" -q run check.yaml --out out >run.log 2>&1); rc=$?; set -e
        secs=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
        if [ $rc = 0 ]; then
          r=$cell/out/run-report.json
          printf '%s\t%s\t%s\t%s\t%s\t0\t%.2f\t%.3f\t%.2f\t%.3f\t%s\t%.2f\t%.3f\t%s\t\n' "$robot" "$place" "$pipe" "$k" \
            "$mesh_error" "$(metric "$r" referencing.translation_mm)" "$(metric "$r" referencing.rotation_deg)" \
            "$(awk -v s="$(metric "$r" cell/cell/workspace/register.sigma_translation)" 'BEGIN { print 1000 * s }')" \
            "$(metric "$r" cell/cell/workspace/register.sigma_rotation_deg)" "$secs" \
            "$(metric "$r" vs_map.translation_mm)" "$(metric "$r" vs_map.rotation_deg)" \
            "$(metric "$r" voxels_padded.robot_inside)" >> "$tsv"
          [ -n "${KEEP:-}" ] || rm -rf "$cell"
        else
          # Past the node's "(type, file:line:col): ", not past the last "): " (a message may hold one).
          reason=$(grep -m1 'error' "$cell/run.log" | sed -E 's/^.*\.yaml:[0-9]+:[0-9]+\): //' | cut -c1-160 | tr '\t' ' ')
          printf '%s\t%s\t%s\t%s\t%s\t%s\tnan\tnan\tnan\tnan\t%s\tnan\tnan\tnan\t%s\n' "$robot" "$place" "$pipe" "$k" \
            "$mesh_error" "$rc" "$secs" "$reason" >> "$tsv"
        fi
      done
    done
  done
done

echo "| robot | placement | pipeline | trials | accepted-right | accepted-wrong | refused | 3σ coverage | worst accepted (truth) | worst vs map | inside | median s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
awk -F'\t' 'function median(str,   a, m, i, j, x) {  # mawk has no asort
    m = split(str, a, " ")
    for (i = 2; i <= m; i++) { x = a[i] + 0; for (j = i - 1; j > 0 && a[j] + 0 > x; j--) a[j + 1] = a[j]; a[j + 1] = x }
    return a[int((m + 1) / 2)]
  }
  NR > 1 {
    key = $1 "\t" $2 "\t" $3; n[key]++; t[key] = t[key] " " $11
    if ($6 != 0) { refused[key]++; next }
    # mesh: judged against the pose the mesh shows when that fit exists (vs map), else against the truth
    mesh = ($3 == "mesh"); vs = mesh && $12 != "nan"
    e_mm = vs ? $12 : $7; e_deg = vs ? $13 : $8
    lim_mm = mesh ? 15 : 5; lim_deg = mesh ? 1.5 : 0.3
    if (e_mm <= lim_mm && e_deg <= lim_deg) right[key]++; else wrong[key]++
    if ($7 <= 3 * $9 && $8 <= 3 * $10) covered[key]++
    acc[key]++; if ($7 > worst_mm[key]) worst_mm[key] = $7; if ($8 > worst_deg[key]) worst_deg[key] = $8
    if (vs) { hasvs[key] = 1; if ($12 > vs_mm[key]) vs_mm[key] = $12; if ($13 > vs_deg[key]) vs_deg[key] = $13 }
    if ($14 != "nan" && $14 + 0 > inside[key]) inside[key] = $14 + 0
  }
  END {
    for (key in n) {
      split(key, f, "\t")
      printf "| %s | %s | %s | %d | %d | %d | %d | %s | %s | %s | %s | %.1f |\n", f[1], f[2], f[3], n[key], right[key],
        wrong[key], refused[key], acc[key] ? sprintf("%d/%d", covered[key], acc[key]) : "-",
        acc[key] ? sprintf("%.1f mm / %.2f°", worst_mm[key], worst_deg[key]) : "-",
        hasvs[key] ? sprintf("%.1f mm / %.2f°", vs_mm[key], vs_deg[key]) : "-", acc[key] ? inside[key] + 0 : "-", median(t[key])
    }
  }' "$tsv" | sort
