#!/usr/bin/env bash
# robot.clear_self's `attached` measured (session 27): every session under SESSIONS (corpus_bench.sh's
# OUT/sessions: ROBOT-PLACEMENT/sim), mapped through the cell `cell.sh` writes for each pipeline, once with the
# shipped default (`attached: free`) and once with `attached: keep` in the cell's params, each written map
# measured by eval.voxels: robot_near (the phantoms round the arm), robot_inside, the cuboid's FN, and FN / FP over
# every true object but the floor and walls. Not a test: about 4 s a cell and pipeline on 2 cores.
#   attached_bench.sh CELLMAP SESSIONS OUT      PIPES="recording frames mesh" (cell.sh's INPUT)
# Prints a line per cell and the totals per pipeline (OUT/cells.tsv holds the lines).
set -euo pipefail
cellmap=$(realpath "$1") sessions=$(realpath "$2") out=$(realpath -m "$3")
here=$(cd "$(dirname "$0")" && pwd)
corpus=$here/../test/corpus
mkdir -p "$out"
: >"$out/cells.tsv"
for session in "$sessions"/*/; do
  name=$(basename "$session") && robot=${name%%-*} && placement=${name#*-}
  for input in ${PIPES:-recording frames mesh}; do
    o=$out/$name-$input
    rm -rf "$o" && mkdir -p "$o" && ln -s "$session/sim" "$o/sim"
    bash "$corpus/cell.sh" "$cellmap" "$robot" "$placement" "$o" 30 1 0.05 -0.04 6 0.02 "$input" >/dev/null \
      2>"$o/new-cell.err" || { echo "attached_bench.sh: $name-$input: cell.sh failed: $(tail -1 "$o/new-cell.err")" >&2; exit 1; }
    # The same cell with `attached: keep` among the params it gives the shipped graph, as a user would set it.
    sed 's/^    params:$/&\n      attached: keep/' "$o/cell/cell.yaml" >"$o/cell/cell_keep.yaml"
    grep -q '^      attached: keep$' "$o/cell/cell_keep.yaml" ||
      { echo "attached_bench.sh: $o/cell/cell.yaml: no include params to add attached: keep to" >&2; exit 2; }
    for variant in free keep; do
      cell=cell.yaml && [ "$variant" = keep ] && cell=cell_keep.yaml
      sed "s|include: cell/cell.yaml|include: cell/$cell|" "$o/check.yaml" >"$o/check_$variant.yaml"
      cat >>"$o/check_$variant.yaml" <<YAML
  - id: voxels_all
    type: eval.voxels
    inputs: {map: cell.occupancy, robot: cell.robot}
    params: {objects_file: sim/ground_truth/objects.yaml}
YAML
      "$cellmap" -q run "$o/check_$variant.yaml" --out "$o/out_$variant" >/dev/null 2>"$o/err_$variant" ||
        echo "attached_bench.sh: $o/check_$variant.yaml failed: $(tail -1 "$o/err_$variant")" >&2
    done
    python3 - "$o" "$name-$input" >>"$out/cells.tsv" <<'PY'
import json, sys
o, name = sys.argv[1], sys.argv[2]
row = [name]
for variant in ("free", "keep"):
    try:
        m = json.load(open(f"{o}/out_{variant}/run-report.json"))["metrics"]
    except (OSError, ValueError):
        row += ["nan"] * 9
        continue
    get = lambda key: next((v for k, v in m.items() if k.endswith(key)), 0)
    row += [get(k) for k in ("voxels_padded.robot_near", "voxels_padded.robot_inside", "voxels_all.fn",
                             "voxels_all.fp", "voxels_all.fp_elsewhere", "attached_voxels", "attached_parts",
                             "voxels_all.truth", "voxels_padded.cuboid.fn")]
print("\t".join(str(x) for x in row))
PY
    tail -1 "$out/cells.tsv"
  done
done
python3 - "$out/cells.tsv" <<'PY'
import collections, sys
cols = ("near", "inside", "fn_all", "fp_all", "fp_elsewhere", "attached", "parts", "truth_all", "fn_cuboid")
tot = collections.defaultdict(lambda: collections.Counter())
for line in open(sys.argv[1]):
    f = line.rstrip("\n").split("\t")
    pipe = f[0].rsplit("-", 1)[1]
    t = tot[pipe]
    t["cells"] += 1
    if "nan" in f:
        t["failed"] += 1
        continue
    for i, c in enumerate(cols):
        t["free " + c] += int(float(f[1 + i]))
        t["keep " + c] += int(float(f[1 + len(cols) + i]))
    t["cells with parts"] += int(float(f[7])) > 0
for pipe, t in tot.items():
    print(f"{pipe}: {t['cells']} cells ({t['failed']} failed); phantoms round the arm keep {t['keep near']} -> "
          f"free {t['free near']}; freed as attached {t['free attached']} voxels in {t['free parts']} parts "
          f"({t['cells with parts']} cells); inside the robot keep {t['keep inside']}, free {t['free inside']}; "
          f"the cuboid's FN keep {t['keep fn_cuboid']}, free {t['free fn_cuboid']}; FN over the "
          f"{t['free truth_all']} voxels of the true objects keep {t['keep fn_all']}, free {t['free fn_all']}; "
          f"FP near them keep "
          f"{t['keep fp_all']}, free {t['free fp_all']}; FP elsewhere keep {t['keep fp_elsewhere']}, free "
          f"{t['free fp_elsewhere']}")
PY
