#!/usr/bin/env bash
# A shipped pipeline end to end on a robot of tests/data, as an integrator runs it (README, "Map your own cell"):
# a simulated session of the Panda's cell (simulate_panda.yaml: a 30-frame recording, its spatial mesh, the truth),
# then `cellmap new-cell` and `cellmap run` on it three ways: the Panda's URDF as published (root panda_link0);
# the same robot wrapped in a rotated, offset y-up `world` root; and the recording with the spatial mesh (new-cell
# then writes cell_mesh_frames.yaml). measure.yaml and the *.fixture.yaml beside this script check each cell's
# referencing error and workspace voxels against the truth. Usage: robot_cells.sh CELLMAP SRC
set -euo pipefail
cellmap=$1
src=$2
here=$src/tests/robots
robots=$src/tests/data/robots
out=$(mktemp -d /tmp/cellmap-robots-XXXXXX)
trap 'rm -rf "$out"' EXIT
session=$out/session
"$cellmap" -q run "$here/simulate_panda.yaml" --out "$session" >/dev/null
# As simulate_panda.yaml poses the robot; the seed 8 cm and 8 degrees from the truth, (0, 1.25, -1.6) yaw 90.
common=(--package "example-robot-data=$robots/example-robot-data" --joint panda_joint2=-0.785
        --joint panda_joint4=-2.356 --joint panda_joint6=1.571 --joint panda_joint7=0.785 --seed 0.06 1.3 -1.6 98)
panda=$robots/example-robot-data/robots/panda_description/urdf/panda.urdf
new_cell() {  # NAME URDF INPUTS...: the cell as new-cell writes it
  local name=$1 urdf=$2
  shift 2
  "$cellmap" -q new-cell --urdf "$urdf" "$@" "${common[@]}" --out "$out/$name" >/dev/null ||
    { echo "FAIL: new-cell for $name"; exit 1; }
}
run_cell() {
  "$cellmap" -q run "$out/$1/cell.yaml" --out "$out/$1/out" >/dev/null 2>"$out/$1.err" ||
    { echo "FAIL: $1: the new cell's graph does not run:"; cat "$out/$1.err"; exit 1; }
}
new_cell panda "$panda" --recording "$session/recording"
run_cell panda
new_cell panda_world "$robots/panda_world/panda_world.urdf" --recording "$session/recording"
# An integrator's zone and edit, as new-cell's files invite them: no frame, so the robot's base frame.
printf 'zones:\n  - {name: fence, kind: keep_out, shape: box, position: [0.4, -0.8, 0.5], size: [1.0, 0.1, 1.0]}\n' \
  >"$out/panda_world/zones.yaml"
printf 'edits:\n  - {op: add, at: [0.3, 0.6, 0.2]}\n' >"$out/panda_world/edits.yaml"
run_cell panda_world
grep -qx 'frame: "panda_link0"' "$out/panda_world/out/zones_controller.yaml" &&
  grep -qx '  base: "panda_link0"' "$out/panda_world/out/robot_pose.yaml" && grep -q '^\* fence' "$out/panda_world/out/zones.scene" ||
  { echo "FAIL: panda_world: the zones, the MoveIt export or the pose file do not use the robot's base frame"; exit 1; }
# A zone file in another frame is refused with its line and both names, and nothing is written.
printf 'frame: world\nzones: []\n' >"$out/panda_world/zones.yaml"
msg=$("$cellmap" -q run "$out/panda_world/cell.yaml" --out "$out/refused" 2>&1) && { echo "FAIL: a zone file in 'world' ran"; exit 1; }
grep -q "zones.yaml:1:8: frame 'world' is not the robot's base frame 'panda_link0'" <<<"$msg" && [ ! -e "$out/refused/workspace.bt" ] ||
  { echo "FAIL: a zone file in 'world' said: $msg"; exit 1; }
new_cell panda_mesh_frames "$panda" --recording "$session/recording" --mesh "$session/spatial_mesh.obj"
grep -q '^    include: ".*/cell_mesh_frames.yaml"$' "$out/panda_mesh_frames/cell.yaml" ||
  { echo "FAIL: new-cell with --recording and --mesh did not pick cell_mesh_frames.yaml"; exit 1; }
run_cell panda_mesh_frames
cp "$here/measure.yaml" "$here"/*.fixture.yaml "$out/"
"$cellmap" check "$out"
