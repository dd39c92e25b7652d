cellmap: 1
description: >
  The spatial-mesh workspace referenced with a few long-throw depth frames: the mesh (sampled by area, as
  cell_mesh.yaml) makes the workspace, and every `frame_step`-th frame of the recording, fused and cleaned as in
  cell_raw_depth.yaml, is what robot.register fits the robot to. A spatial mesh carries the robot with its smooth
  error field (centimetres on a HoloLens mesh), and no fit against the mesh can see that; the depth frames carry
  only the sensor's few-millimetre range bias. Use it when the device records Research Mode depth but the mesh
  is the map you want. The mesh and the recording's poses must be in one world frame: true of one HoloLens
  session (spatial mapping and the StreamRecorder's poses share the device's world), not of a mesh from another
  session.
params:
  on_doubt: fail           # a doubtful registration fails the run (warn: goes on, the fit flagged in the report and the pose file)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  mesh: ../cellmap-out/demo/cell/spatial_mesh.obj
  recording: ../cellmap-out/demo/cell/recording
  frame_step: 3         # every 3rd long-throw frame (30 of the demo's 90) for referencing
  icp: false            # mapping.depth_fuser icp on the referencing frames (it made the corpus fits worse: plugins/robot/README.md)
  align: joint         # the frames' poses and the walk's leftover range bias adjusted together first (mapping.depth_fuser; none: as recorded)
  align_frames: 10     # on at most this many frames spread over the walk, the field taken off all (0: every frame; plugins/robot/README.md)
  calibrate_range: auto    # the range bias, fitted on the floor where it fits (floor: fail if not; off: as recorded)
  range_offset: 0          # with calibrate_range off: the headset's bias on the axis, measured once (m)
  range_edge: 0
  range_scale: 0           # the headset's range scale error, measured once (with any calibrate_range: the floor cannot tell it)
  density: 40000        # points per square metre of mesh
  sample_seed: 1
  seed_file: cells/demo_seed.yaml
  robot: cells/demo_robot.yaml
  urdf: robots/cellbot/cellbot.urdf
  zones: cells/demo_zones.yaml
  edits: cells/demo_edits.yaml
  clean: common/clean.yaml
outputs:
  map: clean.cloud
  reference: ref_clean.cloud
  transform: workspace.transform
  occupancy: workspace.occupancy
  unpadded: workspace.unpadded
  robot: robot.robot
nodes:
  - id: mesh
    type: io.read_mesh
    params: {path: "${mesh}"}
  - id: zup
    type: filter.transform
    inputs: {mesh: mesh.mesh}
    params: {preset: y_up_to_z_up, frame: map}
  - id: sample
    type: mapping.mesh_sampler
    inputs: {mesh: zup.mesh}
    params: {mode: density, density: "${density}", seed: "${sample_seed}"}
  - id: clean
    include: "${clean}"
    inputs: {cloud: sample.cloud}
  - id: recording
    type: mapping.read_stream_recorder
    params: {folder: "${recording}"}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: recording.depth}
    params: {min_range: 1.0, max_range: 3.3, frame_step: "${frame_step}", icp: "${icp}", align: "${align}", align_frames: "${align_frames}", calibrate_range: "${calibrate_range}",
             range_offset: "${range_offset}", range_edge: "${range_edge}", range_scale: "${range_scale}"}
  - id: ref_zup
    type: filter.transform
    inputs: {cloud: fuse.cloud, scans: fuse.scans}
    params: {preset: y_up_to_z_up, frame: map}
  - id: ref_clean
    include: "${clean}"
    inputs: {cloud: ref_zup.cloud}
  - id: robot
    include: "${robot}"
    params: {urdf: "${urdf}"}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${seed_file}"}
  - id: workspace
    include: common/workspace.yaml
    params: {zones: "${zones}", edits: "${edits}", map: depth, map_error: 0.005, on_doubt: "${on_doubt}", attached: "${attached}"}
    inputs: {cloud: clean.cloud, register_map: ref_clean.cloud, robot_cloud: robot.cloud, robot: robot.robot, seed: seed.transform, scans: ref_zup.scans}
  - id: write_map
    type: io.write_cloud
    inputs: {cloud: clean.cloud}
    params: {path: map.pcd}
