cellmap: 1
description: >
  Raw-depth mapping: the HoloLens 2 long-throw frames of a StreamRecorder recording fused with the device's
  poses (1 m to 3.3 m), turned z-up, cleaned, and made into the robot's workspace. Identical to cell_mesh.yaml
  after the mapping nodes.
params:
  on_doubt: fail           # a doubtful registration fails the run (warn: goes on, the fit flagged in the report and the pose file)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  recording: ../cellmap-out/demo/cell/recording
  frames: 0               # map the recording's first this many frames (a walk cut short); 0: all
  stride: 1
  icp: false
  align: joint            # the frames' poses and the walk's leftover range bias adjusted together first (mapping.depth_fuser; none: as recorded)
  align_frames: 10        # on at most this many frames spread over the walk, the field taken off all (0: every frame; plugins/robot/README.md)
  calibrate_range: auto    # the range bias, fitted on the floor where it fits (floor: fail if not; off: as recorded)
  range_offset: 0          # with calibrate_range off: the headset's bias on the axis, measured once (m)
  range_edge: 0
  range_scale: 0           # the headset's range scale error, measured once (with any calibrate_range: the floor cannot tell it)
  map_voxel: 0.01          # the fuser keeps one point per voxel of this edge, their mean: common/clean.yaml's leaf
  scan_voxel: 0.05         # the scans keep one ray per voxel of this edge and frame (0: every point, for ray casting)
  scan_view_cell: 0.2      # and a frame's rays only when no earlier frame stood in this cell looking the same way (0: all)
  seed_file: cells/demo_seed.yaml      # the seed hologram's pose: where registration starts
  robot: cells/demo_robot.yaml        # sub-graph: robot.model with the URDF and the joint values
  urdf: robots/cellbot/cellbot.urdf
  zones: cells/demo_zones.yaml        # safety zones (zones.read), robot base frame
  edits: cells/demo_edits.yaml        # the user's voxel edits (occupancy.read_edits), robot base frame
  clean: common/clean.yaml    # common/clean_basic.yaml: without MLS and planes
  workspace: common/workspace.yaml   # common/workspace_raycast.yaml: free space ray-cast (cell_raw_depth_raycast.yaml)
outputs:
  map: clean.cloud
  transform: workspace.transform
  occupancy: workspace.occupancy
  unpadded: workspace.unpadded
  robot: robot.robot
nodes:
  - id: recording
    type: mapping.read_stream_recorder
    params: {folder: "${recording}"}
  - id: take
    type: mapping.take_frames
    inputs: {depth: recording.depth}
    params: {count: "${frames}"}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: take.depth}
    params: {min_range: 1.0, max_range: 3.3, stride: "${stride}", icp: "${icp}", align: "${align}", align_frames: "${align_frames}", calibrate_range: "${calibrate_range}",
             voxel: "${map_voxel}", scan_voxel: "${scan_voxel}", scan_view_cell: "${scan_view_cell}",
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
