cellmap: 1
description: >
  cell_raw_depth.yaml with coverage (common/coverage.yaml): what of the robot's reach the walk has not seen, and
  where to stand to see it, which the editor shows in its Coverage panel and unseen layer. Not in
  cell_raw_depth.yaml itself: it adds 6% to the demo job (plugins/occupancy/README.md, occupancy.coverage). The
  workspace is left unwired, so a voxel, zone or edit save re-runs none of it. Everything else is
  cell_raw_depth.yaml's; `frames` maps the recording's first frames (a walk cut short). A cell `cellmap new-cell
  --recording` wrote measures it when its cell.yaml includes this graph instead of cell_raw_depth.yaml (it takes
  every parameter new-cell writes) and lists `unseen: cell.unseen` and `standpoints: cell.standpoints` among its
  outputs.
params:
  recording: ../cellmap-out/demo/cell/recording
  frames: 0
  scan_view_cell: 0.2   # coverage casts a frame's rays only when no earlier frame stood in this cell looking the same way
  seed_file: cells/demo_seed.yaml
  robot: cells/demo_robot.yaml        # sub-graph: robot.model with the URDF and the joint values
  urdf: robots/cellbot/cellbot.urdf
  zones: cells/demo_zones.yaml
  edits: cells/demo_edits.yaml
outputs:
  map: cell.map
  transform: cell.transform
  occupancy: cell.occupancy
  unpadded: cell.unpadded
  robot: cell.robot
  unseen: coverage.unseen
  standpoints: coverage.standpoints
nodes:
  - id: cell
    include: cell_raw_depth.yaml
    params: {recording: "${recording}", frames: "${frames}", scan_view_cell: "${scan_view_cell}", seed_file: "${seed_file}",
             robot: "${robot}", urdf: "${urdf}", zones: "${zones}", edits: "${edits}"}
  - id: coverage
    include: common/coverage.yaml
    inputs: {scans: cell/zup.scans, transform: cell.transform, robot: cell.robot}
