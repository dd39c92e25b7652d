cellmap: 1
description: >
  The rest of a live graph (cell_live.yaml, cell_live_replay.yaml): a walk's depth sequence fused (1 m to 3.3 m),
  turned z-up, cleaned, the robot referenced and the workspace made and written as cell_raw_depth.yaml does, with
  coverage (common/coverage.yaml: what of the reach the walk has not seen yet, and where to stand). Fed by a live
  source, the fuser integrates each frame as it comes and the rest runs on the schedule (docs/live.md).
params:
  on_doubt: fail           # a doubtful registration fails the run (warn: goes on, the fit flagged in the report and the pose file)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  stride: 1
  icp: false
  align: joint            # the frames' poses and the walk's leftover range bias adjusted together (mapping.depth_fuser; none: as recorded)
  align_frames: 10        # on at most this many frames, refitted on the floor's schedule (0: all, every pass)
  calibrate_range: auto    # the range bias, fitted on the floor where it fits (floor: fail if not; off: as recorded)
  range_offset: 0          # with calibrate_range off: the headset's bias on the axis, measured once (m)
  range_edge: 0
  range_scale: 0           # the headset's range scale error, measured once (with any calibrate_range: the floor cannot tell it)
  map_voxel: 0.01          # the fuser keeps one point per voxel, their mean: the walk's memory grows with the surface seen
  scan_voxel: 0.05         # and one ray per voxel of this edge and frame, for coverage
  scan_view_cell: 0.2      # and a frame's rays only when no earlier frame stood in this cell looking the same way: bounded memory
  final_refit_frames: 300  # a walk up to this long ends with the batch fusion (the files cellmap run writes); a longer one with its map as fused
  seed_file: ../cells/demo_seed.yaml   # the seed hologram's pose: where registration starts
  robot: ../cells/demo_robot.yaml      # sub-graph: robot.model with the URDF and the joint values
  urdf: ../robots/cellbot/cellbot.urdf
  zones: ../cells/demo_zones.yaml      # safety zones (zones.read), robot base frame
  edits: ../cells/demo_edits.yaml      # the user's voxel edits (occupancy.read_edits), robot base frame
  clean: clean.yaml            # clean_basic.yaml: without MLS and planes
  workspace: workspace.yaml    # workspace_raycast.yaml: free space ray-cast
inputs:
  depth: the walk's posed depth frames (a live source's value so far)
outputs:
  map: clean.cloud
  transform: workspace.transform
  occupancy: workspace.occupancy
  unpadded: workspace.unpadded
  robot: robot.robot
  unseen: coverage.unseen
  standpoints: coverage.standpoints
nodes:
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: graph.depth}
    params: {min_range: 1.0, max_range: 3.3, stride: "${stride}", icp: "${icp}", align: "${align}", align_frames: "${align_frames}", calibrate_range: "${calibrate_range}",
             voxel: "${map_voxel}", scan_voxel: "${scan_voxel}", scan_view_cell: "${scan_view_cell}", final_refit_frames: "${final_refit_frames}",
             range_offset: "${range_offset}", range_edge: "${range_edge}", range_scale: "${range_scale}"}
  - id: zup
    type: filter.transform
    inputs: {cloud: fuse.cloud, scans: fuse.scans}
    params: {preset: y_up_to_z_up, frame: map}
  - id: clean
    include: "${clean}"
    inputs: {cloud: zup.cloud}
  - id: robot
    include: "${robot}"
    params: {urdf: "${urdf}"}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${seed_file}"}
  - id: workspace
    include: "${workspace}"
    params: {zones: "${zones}", edits: "${edits}", on_doubt: "${on_doubt}", attached: "${attached}"}
    inputs: {cloud: clean.cloud, register_map: clean.cloud, robot_cloud: robot.cloud, robot: robot.robot, seed: seed.transform, scans: zup.scans}
  - id: write_map
    type: io.write_cloud
    inputs: {cloud: clean.cloud}
    params: {path: map.pcd}
  - id: coverage
    include: coverage.yaml
    inputs: {scans: zup.scans, transform: workspace.transform, robot: robot.robot}
