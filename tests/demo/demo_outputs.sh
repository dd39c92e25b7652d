#!/usr/bin/env bash
# Runs the demo's graphs (fewer frames) and opens what they write in the tools each file is meant for:
# OctoMap's own tools for the .bt/.ot, PCL's for the clouds, MoveIt's parser's rules for the scene; the report.
set -euo pipefail
cellmap=$1
src=$2
out=$(mktemp -d /tmp/cellmap-demo-XXXXXX)
trap 'rm -rf "$out"' EXIT
bash "$src/graphs/run_demo.sh" "$cellmap" "$out" 30 >/dev/null
# Each file is opened by a tool written apart from cellmap, and what the tool reads back is checked, not only that
# it ran: liboctomap rewrites our .bt and .ot byte for byte (so we write exactly what OctoMap writes for that tree),
# and its conversion of our .ot to .bt is our .bt (both files hold the same map); PCL reads every point of the
# map; the MoveIt scene follows moveit_core's parser's rules (moveit_scene_rules.py) and holds the keep-out zones.
for run in raw_depth mesh mesh_frames; do
  d="$out/$run"
  edit_octree -o "$out/$run-copy.bt" "$d/workspace.bt" >/dev/null && cmp -s "$out/$run-copy.bt" "$d/workspace.bt" ||
    { echo "FAIL: $run/workspace.bt is not what liboctomap (edit_octree) writes for the tree it reads from it"; exit 1; }
  convert_octree "$d/workspace.ot" "$out/$run-copy.ot" >/dev/null && cmp -s "$out/$run-copy.ot" "$d/workspace.ot" ||
    { echo "FAIL: $run/workspace.ot is not what liboctomap (convert_octree) writes for the tree it reads from it"; exit 1; }
  convert_octree "$d/workspace.ot" "$out/$run-from-ot.bt" >/dev/null && cmp -s "$out/$run-from-ot.bt" "$d/workspace.bt" ||
    { echo "FAIL: $run/workspace.ot and workspace.bt hold different maps (convert_octree .ot -> .bt differs)"; exit 1; }
  pcl_pcd2ply "$d/map.pcd" "$out/$run.ply" >/dev/null || { echo "FAIL: pcl_pcd2ply cannot read $run/map.pcd"; exit 1; }
  pcd_points=$(awk '$1 == "POINTS" { print $2; exit }' "$d/map.pcd")
  ply_points=$(awk '$1 == "element" && $2 == "vertex" { print $3; exit }' "$out/$run.ply")
  [ -n "$pcd_points" ] && [ "$pcd_points" -gt 0 ] && [ "$pcd_points" = "$ply_points" ] ||
    { echo "FAIL: $run/map.pcd declares $pcd_points points, PCL read $ply_points"; exit 1; }
  python3 "$src/tests/demo/moveit_scene_rules.py" "$d/zones.scene" walkway below_floor >/dev/null ||
    { echo "FAIL: $(python3 "$src/tests/demo/moveit_scene_rules.py" "$d/zones.scene" walkway below_floor)"; exit 1; }
done
grep -q "Table V" "$out/report.md" && ls "$out"/histogram_*.svg "$out"/timings_*.svg >/dev/null ||
  { echo "FAIL: report.md or its pictures missing"; exit 1; }
# The mesh referenced with depth frames finds the robot as the raw-depth map does (30-frame demo: 2.8 mm, 0.11
# deg; the mesh alone 5-6 cm), and every run's error is a number inside the 3 sigma robot.register reported.
row=$(grep "^| spatial mesh, referenced with depth frames |" "$out/report.md" | head -1)
[ -n "$row" ] && awk -F'|' '{ exit !($3 ~ /[0-9]/ && $4 ~ /[0-9]/ && $3 + 0 < 15 && $4 + 0 < 0.5) }' <<<"$row" ||
  { echo "FAIL: mesh + depth frames referencing: $row"; exit 1; }
for label in "raw depth" "spatial mesh" "spatial mesh, referenced with depth frames"; do
  grep "^| $label | [0-9]" "$out/report.md" | head -1 | awk -F'|' '{ ok = $7 ~ /yes/ } END { exit !ok }' ||
    { echo "FAIL: $label: no referencing error, or one outside its reported 3 sigma"; exit 1; }
done
# An integrator's first day: a cell folder from the demo's recording and robot, run as written.
nc=$out/newcell
joints=(--joint shoulder_lift_joint=-1.2 --joint elbow_joint=1.0 --joint wrist_1_joint=-0.9 --joint wrist_2_joint=0.4)
"$cellmap" -q new-cell --urdf "$src/graphs/robots/cellbot/cellbot.urdf" --recording "$out/cell/recording" \
  "${joints[@]}" --seed 0.69 1.54 -1.6 101 --out "$nc" >/dev/null || { echo "FAIL: new-cell --recording"; exit 1; }
"$cellmap" -q run "$nc/cell.yaml" --out "$nc/out" >/dev/null || { echo "FAIL: the new cell's graph does not run"; exit 1; }
convert_octree "$nc/out/workspace.bt" "$out/newcell.ot" >/dev/null || { echo "FAIL: the new cell's workspace.bt"; exit 1; }
before=$(md5sum "$nc"/*.yaml)
msg=$("$cellmap" -q new-cell --urdf "$src/graphs/robots/cellbot/cellbot.urdf" --mesh "$out/cell/spatial_mesh.obj" \
  --out "$nc" 2>&1) && { echo "FAIL: new-cell replaced a cell without --force"; exit 1; }
grep -qx "error: new-cell: $nc/cell.yaml exists; pass --force to replace the cell's files" <<<"$msg" &&
  [ "$before" = "$(md5sum "$nc"/*.yaml)" ] || { echo "FAIL: new-cell over an existing cell said: $msg"; exit 1; }
"$cellmap" -q new-cell --urdf "$src/graphs/robots/cellbot/cellbot.urdf" --mesh "$out/cell/spatial_mesh.obj" \
  --out "$out/meshcell" >/dev/null || { echo "FAIL: new-cell --mesh does not validate"; exit 1; }
# A seed of five numbers is neither X Y Z YAW nor X Y Z ROLL PITCH YAW: refused, nothing written.
msg=$("$cellmap" -q new-cell --urdf "$src/graphs/robots/cellbot/cellbot.urdf" --mesh "$out/cell/spatial_mesh.obj" \
  --seed 0.69 1.54 -1.6 0 101 --out "$out/seed5" 2>&1) && { echo "FAIL: new-cell took a seed of 5 values"; exit 1; }
[ "$msg" = "error: new-cell: --seed takes X Y Z YAW or X Y Z ROLL PITCH YAW, not 5 values" ] && [ ! -e "$out/seed5" ] ||
  { echo "FAIL: new-cell with a seed of 5 values said: $msg"; exit 1; }
# A robot that does not load (here a xacro file, what ROS-Industrial ships) is refused before any file is written,
# with the URDF's line and what to run, not at the cell's first run.
printf '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="arm">\n  <xacro:include filename="$(find arm_support)/urdf/arm.xacro"/>\n</robot>\n' > "$out/arm.urdf.xacro"
msg=$("$cellmap" -q new-cell --urdf "$out/arm.urdf.xacro" --mesh "$out/cell/spatial_mesh.obj" --out "$out/xacro" 2>&1) &&
  { echo "FAIL: new-cell took a xacro file"; exit 1; }
grep -q "^error: node 'model' (robot.model, $out/xacro/robot.yaml:[0-9]*:[0-9]*): $out/arm.urdf.xacro: line 2: a xacro file, not a URDF ('<xacro:include' is not expanded): expand it first with ROS's xacro" <<<"$msg" &&
  [ "$(tail -1 <<<"$msg")" = "error: new-cell: the robot does not load (above), so no cell was written" ] && [ ! -e "$out/xacro" ] ||
  { echo "FAIL: new-cell with a xacro file said: $msg"; exit 1; }
# Six are roll, pitch and yaw about the map's fixed axes: upside down and turned 90 degrees, qx = qy = 0.7071.
"$cellmap" -q new-cell --urdf "$src/graphs/robots/cellbot/cellbot.urdf" --mesh "$out/cell/spatial_mesh.obj" \
  --seed 0.69 1.54 0.4 180 0 90 --out "$out/hanging" >/dev/null || { echo "FAIL: new-cell --seed of 6 values"; exit 1; }
grep -q "^orientation: \[0.707106781186547[0-9], 0.707106781186547[0-9], [-0-9.e]*, [-0-9.e]*\]" "$out/hanging/seed.yaml" ||
  { echo "FAIL: new-cell --seed 0.69 1.54 0.4 180 0 90 wrote: $(grep orientation "$out/hanging/seed.yaml")"; exit 1; }
echo "demo outputs: liboctomap rewrites .bt/.ot byte for byte and converts .ot to the same .bt; PCL reads every map point; the scenes follow MoveIt's parser; new-cell writes cells that validate and run, and none whose robot does not load"
