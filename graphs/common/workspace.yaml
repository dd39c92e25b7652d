cellmap: 1
description: >
  From a cleaned map to what the planner and the controller load: the robot found from its seed, the map in the
  robot's base frame cropped to its reach, the robot's own points removed, an OctoMap at the planner's leaf size
  marking every voxel that holds a point (all else unknown), then finish.yaml: the user's edits, padded,
  allowed-contact zones cleared, the robot's own volume cleared; the registered pose (robot_pose.yaml / .json),
  .bt/.ot, zones and a MoveIt scene written. workspace_raycast.yaml is the same with free space ray-cast.
params:
  reach: 1.3            # D_reach: radius of the robot's reach about its base [m]
  leaf: 0.05            # D_leaf: the planner's voxel size [m]
  pad_levels: 1
  base_snap: 0.004      # map points within this above z = 0 (the surface the robot stands on) go to the voxel below [m]
  self_distance: 0.03   # map points this close to the robot's surface are the robot's own [m]
  self_padding: 0.02    # no occupied voxel may meet the robot's shapes grown by this [m]
  map: depth            # what the map was made from: depth or mesh (robot.register's defaults for it)
  map_error: 0.005      # RMS error of the map itself at the robot [m] (raw depth's range bias; a mesh's field)
  on_doubt: fail        # a doubtful registration fails the run (warn: goes on, flagged in the report)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  zones: ../cells/demo_zones.yaml
  edits: ../cells/demo_edits.yaml
inputs:
  cloud: cleaned map, z up, map frame
  register_map: the cloud the robot is found in (the cleaned map, or a few depth frames in cell_mesh_frames.yaml)
  robot_cloud: the robot's sampled surface in its base frame (robot.model)
  robot: the posed robot (robot.model), for its own volume
  seed: the seed hologram's pose (robot.seed)
  scans: the fuser's scans, z up, map frame (robot.register checks the fit against them; workspace_raycast.yaml also ray-casts them)
outputs:
  transform: register.transform
  cloud: voxel.cloud
  occupancy: finish.occupancy
  unpadded: finish.unpadded
  zones: finish.zones
nodes:
  - id: register
    type: robot.register
    inputs: {map: graph.register_map, robot: graph.robot_cloud, model: graph.robot, seed: graph.seed, scans: graph.scans}
    params: {map: "${map}", map_error: "${map_error}", on_doubt: "${on_doubt}"}
  - id: write_pose
    type: robot.write_pose
    inputs: {transform: register.transform, quality: register.quality}
    params: {path: robot_pose.yaml, json: robot_pose.json}
  - id: self
    type: robot.self_filter
    inputs: {cloud: graph.cloud, transform: register.transform, robot_cloud: graph.robot_cloud}
    params: {distance: "${self_distance}"}
  - id: to_base
    type: filter.transform
    inputs: {cloud: self.cloud, transform: register.transform}   # into the registration's target: the robot base
  - id: reach
    type: filter.crop
    inputs: {cloud: to_base.cloud}
    params: {shape: sphere, center: [0, 0, 0], radius: "${reach}"}
  - id: voxel
    type: filter.voxel_grid
    inputs: {cloud: reach.cloud}
    params: {leaf: "${leaf}"}
  - id: build
    type: occupancy.build
    inputs: {cloud: voxel.cloud}
    params: {mode: mark, leaf: "${leaf}", base_snap: "${base_snap}"}
  - id: finish
    include: finish.yaml
    params: {reach: "${reach}", attached: "${attached}", pad_levels: "${pad_levels}", self_padding: "${self_padding}", zones: "${zones}", edits: "${edits}"}
    inputs: {occupancy: build.occupancy, robot: graph.robot}
  - id: write_cloud
    type: io.write_cloud
    inputs: {cloud: voxel.cloud}
    params: {path: workspace_cloud.pcd}
