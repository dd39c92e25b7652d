#!/usr/bin/env bash
# Runs the demo's graphs (fewer frames) and opens what they write in the tools each file is meant for:
# OctoMap's own tools for the .bt/.ot, PCL's for the clouds; checks the MoveIt scene's structure and the report.
set -euo pipefail
cellmap=$1
src=$2
out=$(mktemp -d /tmp/cellmap-demo-XXXXXX)
trap 'rm -rf "$out"' EXIT
bash "$src/graphs/run_demo.sh" "$cellmap" "$out" 30 >/dev/null
for run in raw_depth mesh mesh_frames; do
  d="$out/$run"
  convert_octree "$d/workspace.bt" "$out/$run.ot" >/dev/null && [ -s "$out/$run.ot" ] || { echo "FAIL: convert_octree on $run/workspace.bt"; exit 1; }
  edit_octree -o "$out/$run-edit.bt" "$d/workspace.bt" >/dev/null || { echo "FAIL: edit_octree on $run/workspace.bt"; exit 1; }
  cmp_out=$(compare_octrees "$d/workspace.ot" "$d/workspace.ot")
  grep -q "KLD: 0" <<<"$cmp_out" || { echo "FAIL: compare_octrees on $run/workspace.ot"; exit 1; }
  pcl_pcd2ply "$d/map.pcd" "$out/$run.ply" >/dev/null || { echo "FAIL: pcl_pcd2ply on $run/map.pcd"; exit 1; }
  head -1 "$d/zones.scene" | grep -q "cellmap_zones" && grep -q "^\* walkway" "$d/zones.scene" && tail -1 "$d/zones.scene" | grep -qx "\." ||
    { echo "FAIL: $run/zones.scene is not a MoveIt scene with the keep-out zones"; exit 1; }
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
echo "demo outputs: .bt/.ot open in convert_octree, edit_octree, compare_octrees; clouds in pcl_pcd2ply; scene and report present; new-cell writes cells that validate and run"
