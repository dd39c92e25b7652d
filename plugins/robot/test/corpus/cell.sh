#!/usr/bin/env bash
# Makes one corpus cell as a user would: simulate it, `cellmap new-cell` on the recording (or the spatial mesh),
# and a graph check.yaml beside that includes the new cell and measures it against the simulation's truth.
# cell.sh CELLMAP ROBOT PLACEMENT OUT [FRAMES [SEED [DX DY DYAW [MESH_ERROR [INPUT [BIAS_FORM]]]]]]
# The seed hologram stands DX, DY (m) and DYAW (deg) off the true base (default 0.05 -0.04 6); INPUT is
# recording (new-cell --recording: the raw-depth pipeline, default), mesh (--mesh: the spatial mesh) or frames
# (both: the mesh referenced with the depth frames); BIAS_FORM is sim.cell's range-bias form (simulate.sh; default
# radial). Run OUT/check.yaml to map and measure.
set -euo pipefail
cellmap=$1 robot=$2 placement=$3 out=$(realpath -m "$4") frames=${5:-12} seed=${6:-1}
dx=${7:-0.05} dy=${8:--0.04} dyaw=${9:-6} mesh_error=${10:-0.02} input=${11:-recording} bias_form=${12:-radial}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../../.." && pwd)
data=$repo/tests/data/robots
# A session already in OUT/sim (corpus_bench.sh links one there for every trial) is used as it is.
if [ -d "$out/sim" ]; then
  line=$(grep "^$robot|" "$here/robots.txt")
else
  line=$(bash "$here/simulate.sh" "$cellmap" "$robot" "$placement" "$out" "$frames" "$seed" "$mesh_error" "$bias_form")
fi
IFS='|' read -r _ urdf package base size joints <<<"$line"

# The true base in the z-up map (sim's truth is in the HoloLens world, y up: z-up (x, y, z) = world (x, -z, y)),
# moved by the seed's offset and turned DYAW about its own z; a robot not upright (hanging) gets roll and pitch too.
seed_args=$(awk -v dx="$dx" -v dy="$dy" -v dyaw="$dyaw" '
  BEGIN { r = 0 }  # a subscript of an unset r would be "", not 0
  /^matrix:/ { m = 1; next }
  m && r < 3 { s = $0; gsub(/^ *- *\[|\]/, "", s); split(s, a, ","); for (i = 1; i <= 4; i++) M[r, i - 1] = a[i] + 0; r++ }
  END {
    for (j = 0; j < 3; j++) { R[0, j] = M[0, j]; R[1, j] = -M[2, j]; R[2, j] = M[1, j] }
    deg = 45 / atan2(1, 1); c = cos(dyaw / deg); s = sin(dyaw / deg)
    for (i = 0; i < 3; i++) { S[i, 0] = R[i, 0] * c + R[i, 1] * s; S[i, 1] = R[i, 1] * c - R[i, 0] * s; S[i, 2] = R[i, 2] }
    c = sqrt(S[0, 0] ^ 2 + S[1, 0] ^ 2); pitch = atan2(-S[2, 0], c) * deg
    yaw = atan2(S[1, 0], S[0, 0]) * deg; roll = atan2(S[2, 1], S[2, 2]) * deg
    if (c < 1e-9) { roll = 0; yaw = atan2(-S[0, 1], S[1, 1]) * deg }  # pitch +-90: roll and yaw turn about one axis
    if (pitch ^ 2 < 1e-12) pitch = 0; if (roll ^ 2 < 1e-12) roll = 0  # printed as 0, not -0
    # The offset lies in the plane the robot is mounted on: the horizontal one for a robot standing or hanging;
    # on a wall or a tilted mount DX across it level and DY up it (a hologram set on the mount, not off it).
    ox = dx; oy = dy; oz = 0
    if (R[2, 2] ^ 2 < 0.9999) {
      h = sqrt(R[0, 2] ^ 2 + R[1, 2] ^ 2); hx = -R[1, 2] / h; hy = R[0, 2] / h    # level across: z x axis
      vx = -R[2, 2] * hy; vy = R[2, 2] * hx; vz = R[0, 2] * hy - R[1, 2] * hx      # up it: axis x level
      ox = dx * hx + dy * vx; oy = dx * hy + dy * vy; oz = dy * vz
    }
    printf "%.4f %.4f %.4f", M[0,3] + ox, -M[2,3] + oy, M[1,3] + oz
    if (roll * roll + pitch * pitch < 1e-8) printf " %.3f", atan2(-M[2,0], M[0,0]) * deg + dyaw
    else printf " %.3f %.3f %.3f", roll, pitch, yaw }' \
  "$out/sim/ground_truth/robot_pose.yaml")
args=(--urdf "$data/$urdf" --out "$out/cell" --seed $seed_args)
case $input in
  recording) args+=(--recording "$out/sim/recording") ;;
  mesh) args+=(--mesh "$out/sim/spatial_mesh.obj") ;;
  frames) args+=(--mesh "$out/sim/spatial_mesh.obj" --recording "$out/sim/recording") ;;
  *) echo "cell.sh: INPUT is recording, mesh or frames, not '$input'" >&2; exit 2 ;;
esac
for j in $joints; do args+=(--joint "$j"); done
[ -n "$package" ] && args+=(--package "${package%%=*}=$data/${package#*=}")
"$cellmap" -q new-cell "${args[@]}" >/dev/null

cat > "$out/check.yaml" <<YAML
cellmap: 1
description: The corpus cell $robot / $placement as new-cell wrote it (cell/), measured against the simulation's truth (sim/).
nodes:
  - id: cell
    include: cell/cell.yaml
  - id: referencing
    type: eval.referencing
    inputs: {transform: cell.transform}
    params: {truth_file: sim/ground_truth/robot_pose.yaml, invert: true, truth_preset: y_up_to_z_up}
  - id: voxels
    type: eval.voxels
    inputs: {map: cell.unpadded, robot: cell.robot}
    params: {objects_file: sim/ground_truth/objects.yaml, evaluate: [cuboid]}
  - id: voxels_padded
    type: eval.voxels
    inputs: {map: cell.occupancy, robot: cell.robot}
    params: {objects_file: sim/ground_truth/objects.yaml, evaluate: [cuboid]}
YAML
echo "$line"
