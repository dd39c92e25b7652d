cellmap: 1
description: >
  cell_raw_depth.yaml with free space: the workspace ray-cast from each depth frame's sensor origin
  (common/workspace_raycast.yaml) instead of marked, so the OctoMap holds free, occupied and unknown cells within
  the robot's reach, and the editor can show free and unknown space. Everything else is cell_raw_depth.yaml's.
params:
  recording: ../cellmap-out/demo/cell/recording
  seed_file: cells/demo_seed.yaml
  zones: cells/demo_zones.yaml
  edits: cells/demo_edits.yaml
outputs:
  map: cell.map
  transform: cell.transform
  occupancy: cell.occupancy
  unpadded: cell.unpadded
  robot: cell.robot
nodes:
  - id: cell
    include: cell_raw_depth.yaml
    params: {recording: "${recording}", seed_file: "${seed_file}", zones: "${zones}", edits: "${edits}",
             workspace: common/workspace_raycast.yaml, scan_voxel: 0, scan_view_cell: 0}   # every point's ray, of every frame, carves free space
