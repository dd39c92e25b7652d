cellmap: 1
description: >
  Mesh-sampled mapping: the HoloLens spatial-mapping mesh (Device Portal OBJ, y up) sampled by area, turned
  z-up, cleaned, and made into the robot's workspace. Identical to cell_raw_depth.yaml after the mapping nodes.
params:
  on_doubt: fail           # a doubtful registration fails the run (warn: goes on, the fit flagged in the report and the pose file)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  mesh: ../cellmap-out/demo/cell/spatial_mesh.obj
  density: 40000        # points per square metre of mesh
  sample_seed: 1
  map_error: 0.05       # RMS error of the spatial mesh [m] (sim.cell's mesh_error; ~5 cm for a HoloLens mesh)
  seed_file: cells/demo_seed.yaml      # the seed hologram's pose: where registration starts
  robot: cells/demo_robot.yaml        # sub-graph: robot.model with the URDF and the joint values
  urdf: robots/cellbot/cellbot.urdf
  zones: cells/demo_zones.yaml        # safety zones (zones.read), robot base frame
  edits: cells/demo_edits.yaml        # the user's voxel edits (occupancy.read_edits), robot base frame
  clean: common/clean.yaml    # common/clean_basic.yaml: without MLS and planes
outputs:
  map: clean.cloud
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
  - id: robot
    include: "${robot}"
    params: {urdf: "${urdf}"}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${seed_file}"}
  - id: workspace
    include: common/workspace.yaml
    params: {zones: "${zones}", edits: "${edits}", map: mesh, map_error: "${map_error}", on_doubt: "${on_doubt}", attached: "${attached}"}
    inputs: {cloud: clean.cloud, register_map: clean.cloud, robot_cloud: robot.cloud, robot: robot.robot, seed: seed.transform}
  - id: write_map
    type: io.write_cloud
    inputs: {cloud: clean.cloud}
    params: {path: map.pcd}
