#!/usr/bin/env bash
# Simulates one corpus robot in one placement:
#   simulate.sh CELLMAP ROBOT PLACEMENT OUT [FRAMES [SEED [MESH_ERROR [BIAS_FORM[:AMPLITUDE[:PERIOD]]]]]]
# ROBOT is an id of robots.txt, PLACEMENT one of floor, table, pedestal, wall, ceiling (hanging upside down),
# wallmount (on the wall's face), tilted (on a plate tilted 30 deg), riser (4 cm up on a block narrower than the
# base, which the URDF does not hold). Writes OUT/robot.yaml (the robot
# as rendered: visual geometry, posed, in the base link the pipeline's map is in) and OUT/sim/ (sim.cell's
# recording, spatial_mesh.obj and ground_truth/), and prints the robot's line of robots.txt. SIM_URDF, when set,
# is the URDF sim renders instead of the robot's own (run_fixture.sh's -tool: the robot carrying what its URDF lacks).
# SIM_SET, when set, overrides simulate.yaml's params as NAME=VALUE words, after what this script sets: e.g.
# "walk_radius=1.2 head_height=1.45" or "range_std=0.005 dropout=0.1", walks and sensors the corpus was not tuned on.
# SIM_JOINT_ERROR (rad), when set, is added to every joint value robots.txt gives before sim renders the robot, so
# the cell that maps it (cell.sh, with robots.txt's values) is told joint values that are that far off the robot's.
set -euo pipefail
cellmap=$1 robot=$2 placement=$3 out=$(realpath -m "$4") frames=${5:-12} seed=${6:-1} mesh_error=${7:-0.02}
bias_form=${8:-radial}  # sim.cell's bias_form: radial (sim's default), table1, smooth, rows, scale, wiggle
amplitude=()            # :AMPLITUDE (m): sim.cell's bias_amplitude for smooth, rows, scale and wiggle (default 0.014)
IFS=: read -r bias_form amp period <<<"$bias_form"  # :PERIOD (m): the wiggle form's bias_period (default 1.2)
[ -n "$amp" ] && amplitude+=(--set "bias_amplitude=$amp")
[ -n "$period" ] && amplitude+=(--set "bias_period=$period")
here=$(cd "$(dirname "$0")" && pwd)
data=$(cd "$here/../../../../tests/data/robots" && pwd)
line=$(grep "^$robot|" "$here/robots.txt") || { echo "simulate.sh: no robot '$robot' in $here/robots.txt" >&2; exit 2; }
IFS='|' read -r _ urdf package base size joints <<<"$line"
if [ -n "${SIM_JOINT_ERROR:-}" ]; then
  joints=$(for j in $joints; do awk -v j="$j" -v e="$SIM_JOINT_ERROR" 'BEGIN { split(j, f, "="); printf "%s=%.6f ", f[1], f[2] + e }'; done)
  joints=${joints% }
fi
case $placement in floor|table|pedestal|wall|ceiling|wallmount|tilted|riser) ;; *) echo "simulate.sh: unknown placement '$placement'" >&2; exit 2;; esac
cells=$here/cells; [ "$size" = large ] && cells=$here/cells/large

# The walk: around the robot, its radius by the robot's size, looking at the height the robot's arm is at; in
# front of the wall only (the wall is the floor's x_min edge behind the robot).
radius=1.8 center="[0, 0]" arc=300 start=180
declare -A look=([floor]=0.4 [table]=1.0 [pedestal]=0.8 [wall]=0.4 [ceiling]=1.6 [wallmount]=1.0 [tilted]=0.8 [riser]=0.4)
if [ "$size" = large ]; then radius=2.4; look=([floor]=0.6 [table]=1.3 [pedestal]=1.1 [wall]=0.6 [ceiling]=2.1 [wallmount]=1.3 [tilted]=1.1 [riser]=0.6); fi
if [ "$placement" = wall ] || [ "$placement" = wallmount ]; then
  arc=150 start=-75 center="[0.3, 0]"
  [ "$size" = large ] && arc=170 start=-85 center="[0.5, 0]"
fi

overrides=()
for w in ${SIM_SET:-}; do overrides+=(--set "$w"); done

packages=""; [ -n "$package" ] && packages="${package%%=*}: \"$data/${package#*=}\""
mkdir -p "$out"
cat > "$out/robot.yaml" <<YAML
cellmap: 1
description: The corpus robot $robot as simulate.sh rendered it (visual geometry, base frame '${base:-the URDF root}').
outputs:
  robot: model.robot
nodes:
  - id: model
    type: robot.model
    params:
      urdf: "${SIM_URDF:-$data/$urdf}"
      packages: {$packages}
      use_ros_package_path: false
      geometry: visual
      base_frame: "$base"
      joints: {$(sed 's/=/: /g; s/ /, /g; s/:,/:/g' <<<"$joints")}
YAML
"$cellmap" -q run "$here/simulate.yaml" --set robot="$out/robot.yaml" --set cell="$cells/$placement.yaml" \
  --set frames="$frames" --set seed="$seed" --set mesh_error="$mesh_error" --set bias_form="$bias_form" "${amplitude[@]}" --set walk_radius=$radius \
  --set "walk_center=$center" --set arc=$arc --set start_angle=$start --set look_height=${look[$placement]} \
  "${overrides[@]}" --out "$out/sim" >/dev/null
echo "$line"  # the values the cell is told, not SIM_JOINT_ERROR's
