#!/usr/bin/env bash
# E57 files written by tools other than cellmap (tests/data/scans/e57-libe57format): libE57Format's own coloured
# cube as doubles and as floats, and las2e57's cube as scaled integers. The oracle is the files' writers, not our
# reader: the point count is the recordCount their XML declares, and each writer put its points on the faces of
# the cube [-0.5, 0.5]^3 (libE57Format 1280 to a face), so every point read must lie on a face. A file of zero
# points is refused: there is nothing to map. Usage: e57_outside_writers.sh RUNNER SOURCE_DIR
set -uo pipefail
runner=$1 src=$2
data=$src/tests/data/scans/e57-libe57format
graph=$src/plugins/io/test/graphs/good/e57_libe57format.yaml
out=$(mktemp -d /tmp/cellmap-e57-XXXXXX)
trap 'rm -rf "$out"' EXIT
bad=0
for f in ColouredCubeDouble ColouredCubeFloat ColourRepresentation; do
  declared=$(tr -d '\0' <"$data/$f.e57" | grep -ao '<points type="CompressedVector"[^>]*recordCount="[0-9]*"' | head -1 | grep -o '[0-9]*"$' | tr -d '"')
  "$runner" -q run "$graph" --set file=$f.e57 --out "$out/$f" >/dev/null 2>"$out/$f.err" ||
    { echo "FAIL: $f.e57 was refused: $(grep error "$out/$f.err")"; bad=1; continue; }
  verdict=$(python3 - "$out/$f/cube.xyz" "$declared" "$f" <<'PY'
import collections, sys
path, declared, name = sys.argv[1], int(sys.argv[2]), sys.argv[3]
pts = [tuple(map(float, l.split()[:3])) for l in open(path) if l.strip() and not l.startswith('#')]
off = [p for p in pts if abs(max(abs(c) for c in p) - 0.5) > 1e-6]
faces = collections.Counter((i, p[i] > 0) for p in pts for i in range(3) if abs(abs(p[i]) - 0.5) <= 1e-6)
if len(pts) != declared: print(f"{len(pts)} points read, the file declares {declared}")
elif off: print(f"{len(off)} points off the cube's faces, e.g. {off[0]}")
elif name.startswith('ColouredCube') and set(faces.values()) != {1280}: print(f"faces hold {dict(faces)}, not 1280 each")
else: print("ok")
PY
)
  [ "$verdict" = ok ] || { echo "FAIL: $f.e57: $verdict"; bad=1; }
done
msg=$("$runner" -q run "$graph" --set file=ZeroPoints.e57 --out "$out/zero" 2>&1); rc=$?
want="holds no points: nothing to map"
[ $rc -eq 1 ] && grep -q "ZeroPoints.e57: $want" <<<"$msg" && [ ! -e "$out/zero/cube.xyz" ] ||
  { echo "FAIL: ZeroPoints.e57 (exit $rc): $msg"; bad=1; }
[ $bad -eq 0 ] && echo "e57: 3 files of other writers read whole and on their cubes; an empty one refused"
exit $bad
