#!/usr/bin/env bash
# How much of the registered robot the depth frames saw through (robot.register's seen_through, step 9 of the
# README), on every corpus cell: the robot as `cellmap new-cell` writes it with its joint values, and the same
# cell with them left out (every joint at 0, as new-cell writes it without --joint). What max_seen_through was
# chosen from. Not a test: about 10 minutes on 2 cores.
#   seen_through.sh CELLMAP OUT      ROBOTS="kr5 iiwa ..." PLACES="floor ..." PIPES="raw frames" (defaults: all)
# Sessions: OUT/sessions/ROBOT-PLACE (simulate.sh, 30 frames, walk seed 1, made when missing; link corpus_bench.sh's
# there to share them). The cells run with on_doubt: warn (a copy of the shipped graphs in OUT/graphs), so that every
# share is read, refused or not. Prints one line a cell: robot, placement, pipeline, joints (right|zero), the share,
# fitness, and the fit's error against the truth (mm, deg).
set -euo pipefail
cellmap=$(realpath "$1") out=$(realpath -m "$2")
here=$(cd "$(dirname "$0")" && pwd)
corpus=$here/../test/corpus
repo=$(cd "$here/../../.." && pwd)
robots=${ROBOTS:-$(grep -v '^#' "$corpus/robots.txt" | cut -d'|' -f1 | tr '\n' ' ')}
places=${PLACES:-floor table pedestal wall} pipes=${PIPES:-raw frames}
mesh_errors=(0.01 0.02 0.03)  # as corpus_bench.sh cycles them, so its sessions can be shared
mkdir -p "$out"
rm -rf "$out/graphs" && cp -r "$repo/graphs" "$out/graphs"
sed -i 's/^  on_doubt: fail /  on_doubt: warn /' "$out/graphs/common/workspace.yaml"
export CELLMAP_GRAPHS=$out/graphs
all_places=(floor table pedestal wall)
metric() { node -e 'const m=require(process.argv[1]).metrics; const k=Object.keys(m).find(k=>k.endsWith(process.argv[2])); console.log(k===undefined?"nan":m[k])' "$1" "$2"; }
for robot in $robots; do
  ri=$(grep -v '^#' "$corpus/robots.txt" | cut -d'|' -f1 | grep -nx "$robot" | cut -d: -f1)
  for place in $places; do
    pi=0; for i in "${!all_places[@]}"; do [ "${all_places[$i]}" = "$place" ] && pi=$i; done
    e=${mesh_errors[$(((ri * 4 + pi) % 3))]}
    sim=$out/sessions/$robot-$place
    [ -d "$sim/sim" ] || bash "$corpus/simulate.sh" "$cellmap" "$robot" "$place" "$sim" 30 1 "$e" >/dev/null
    for pipe in $pipes; do
      input=recording; [ "$pipe" = frames ] && input=frames
      for joints in right zero; do
        d=$out/$robot-$place-$pipe-$joints
        rm -rf "$d"; mkdir -p "$d"; ln -s "$sim/sim" "$d/sim"
        # Trial 0 of corpus_bench.sh: the seed 20 cm and 20 degrees off.
        bash "$corpus/cell.sh" "$cellmap" "$robot" "$place" "$d" 30 1 0.2 0 20 "$e" "$input" >/dev/null
        [ "$joints" = zero ] && sed -i 's/^\(      joints: \).*/\1{}/' "$d/cell/robot.yaml"
        if (cd "$d" && "$cellmap" -q run check.yaml --out out >/dev/null 2>&1); then
          r=$d/out/run-report.json
          printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$robot" "$place" "$pipe" "$joints" "$(metric "$r" register.seen_through)" \
            "$(metric "$r" register.fitness)" "$(metric "$r" referencing.translation_mm)" "$(metric "$r" referencing.rotation_deg)"
        else
          printf '%s\t%s\t%s\t%s\tfailed\n' "$robot" "$place" "$pipe" "$joints"
        fi
        rm -rf "$d/out"/*.bt "$d/out"/*.ot "$d/out"/*.pcd
      done
    done
  done
done
