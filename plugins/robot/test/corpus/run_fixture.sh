#!/usr/bin/env bash
# CI: one corpus cell end to end through the shipped pipeline as a user runs it, then its fixture.
# run_fixture.sh CELLMAP fixtures/ROBOT-PLACEMENT[-mesh|-frames|-nojoints|-jointoff|-table1|-wiggle|-wiggle3|-scale|-coverage|-tool].fixture.yaml
# Simulates ROBOT in PLACEMENT (cell.sh: 12 frames, the seed 6.4 cm / 6 deg off), writes the cell with
# `cellmap new-cell` (the recording; -mesh: the spatial mesh; -frames: both; -nojoints: the recording, the cell's
# robot.yaml without the joint values, as new-cell writes it when --joint is forgotten; -jointoff: the recording of the
# robot standing 0.02 rad (1.15 deg) further on at each joint robots.txt sets than the values the cell is told
# (SIM_JOINT_ERROR); -table1: the recording, sim's range bias of the paper's Table I instead of the radial
# default; -wiggle, -wiggle3: the recording, sim's wiggle
# form, 5 or 3 mm over a 1.2 m period of the range; -scale: the recording, every range 0.7% too long; -coverage: the
# recording, the cell switched to cell_raw_depth_coverage.yaml and its standpoints cropped; -tool: the recording of
# the robot carrying a gripper on its last link, which the URDF the cell is made from does not hold) and
# `cellmap check`s the fixture on check.yaml, which runs the new cell's cell.yaml and measures it against the truth.
set -euo pipefail
cellmap=$(realpath "$1") fixture=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
name=$(basename "$fixture" .fixture.yaml)
IFS=- read -r robot placement input <<<"$name"
work=$(mktemp -d "${TMPDIR:-/tmp}/cellmap-corpus-$name.XXXXXX")
trap 'rm -rf "$work"' EXIT
variant=${input:-recording}
bias_form=radial
[ "$variant" = nojoints ] && input=recording
[ "$variant" = jointoff ] && input=recording && export SIM_JOINT_ERROR=0.02
[ "$variant" = table1 ] && input=recording bias_form=table1
[ "$variant" = wiggle ] && input=recording bias_form=wiggle:0.005:1.2
[ "$variant" = wiggle3 ] && input=recording bias_form=wiggle:0.003:1.2
[ "$variant" = scale ] && input=recording bias_form=scale:0.014
[ "$variant" = coverage ] && input=recording
if [ "$variant" = tool ]; then
  input=recording
  data=$here/../../../../tests/data/robots
  urdf=$(cd "$data" && realpath "$(grep "^$robot|" "$here/robots.txt" | cut -d'|' -f2)")
  # The last link: the one child no joint has as its parent. The gripper: an 8 x 9 x 7 cm body and two fingers
  # along its x.
  tip=$(tr -s '\r\n\t ' ' ' <"$urdf" | grep -o '<\(parent\|child\) *link="[^"]*"' |
    awk -F'"' '/parent/ { p[$2] = 1 } /child/ { c[$2] = 1 } END { for (l in c) if (!(l in p)) print l }')
  [ "$(wc -w <<<"$tip")" = 1 ] || { echo "run_fixture.sh: -tool needs one last link in $urdf, not '$tip'" >&2; exit 2; }
  gripper='<link name="gripper_not_in_urdf">'
  for b in "0.06 0 0|0.08 0.09 0.07" "0.13 0.03 0|0.06 0.015 0.03" "0.13 -0.03 0|0.06 0.015 0.03"; do
    gripper+="<visual><origin xyz=\"${b%|*}\"/><geometry><box size=\"${b#*|}\"/></geometry></visual>"
  done
  gripper+="</link><joint name=\"gripper_mount\" type=\"fixed\"><parent link=\"$tip\"/><child link=\"gripper_not_in_urdf\"/></joint>"
  # The copy sits beside links to everything in the URDF's folder, so its relative mesh paths still resolve.
  mkdir "$work/tool"
  ln -s "$(dirname "$urdf")"/* "$work/tool/"
  sed "s#</robot>#$gripper</robot>#" "$urdf" >"$work/tool/tool.urdf"
  export SIM_URDF=$work/tool/tool.urdf
fi
bash "$here/cell.sh" "$cellmap" "$robot" "$placement" "$work" 12 1 0.05 -0.04 6 0.02 "${input:-recording}" "$bias_form" >/dev/null
[ "$variant" = nojoints ] && sed -i 's/^\(      joints: \).*/\1{}/' "$work/cell/robot.yaml"
if [ "$variant" = tool ]; then
  # The written map against the robot as sim rendered it, gripper and all: none of its voxels may be left.
  cat >>"$work/check.yaml" <<EOF
  - id: carried
    include: robot.yaml
  - id: voxels_carried
    type: eval.voxels
    inputs: {map: cell.occupancy, robot: carried.robot}
    params: {objects_file: sim/ground_truth/objects.yaml, evaluate: [cuboid]}
EOF
fi
if [ "$variant" = coverage ]; then
  # The cell measuring its coverage as cell_raw_depth_coverage.yaml's description says a user's cell does. Its
  # standpoints are put in the world by the true base pose (y up) and cropped to eyes 1.2-2.0 m above the floor,
  # where the walk's head was (1.6 m), whatever the robot is mounted on. The floor's world y is world_from_cell's
  # (the cell's z up is the world's y).
  sed -i 's#/cell_raw_depth.yaml"#/cell_raw_depth_coverage.yaml"#; s#^  robot: cell.robot$#&\n  unseen: cell.unseen\n  standpoints: cell.standpoints#' "$work/cell/cell.yaml"
  truth=$work/sim/ground_truth/robot_pose.yaml
  base_in_world=$(awk '/^matrix:/ { p = 1; next } p && /^ *- \[/ { r = $0; sub(/^ *- \[/, "", r); sub(/\].*/, "", r)
    m = m (n++ ? ", " : "") r; if (n == 4) exit } END { print m }' "$truth")
  floor_y=$(awk '/^world_from_cell:/ { p = 1; next } p && ++n == 2 { sub(/\].*/, ""); print $NF }' "$truth")
  lo=$(awk -v f="$floor_y" 'BEGIN { print f + 1.2 }') hi=$(awk -v f="$floor_y" 'BEGIN { print f + 2.0 }')
  cat >>"$work/check.yaml" <<EOF
  - id: eyes_in_world
    type: filter.transform
    inputs: {cloud: cell.standpoints}
    params: {matrix: [$base_in_world], frame: world}
  - id: eyes
    type: filter.crop
    inputs: {cloud: eyes_in_world.cloud}
    params: {shape: box, min: [-10, $lo, -10], max: [10, $hi, 10]}
EOF
fi
cp "$fixture" "$work/"
"$cellmap" check "$work"
