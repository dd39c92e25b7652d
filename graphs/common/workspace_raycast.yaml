cellmap: 1
description: >
  workspace.yaml with free space: the robot found from its seed, its own points taken out of the map and of the
  fuser's scans, the scans moved into the robot's base frame and ray-cast from each sensor origin into an
  OctoMap kept to the robot's reach (free, occupied and unknown cells), then finish.yaml as for workspace.yaml.
  Same inputs, parameters and outputs as workspace.yaml, so a graph switches with its `workspace` parameter.
params:
  reach: 1.3            # D_reach: radius of the robot's reach about its base [m]
  leaf: 0.05            # D_leaf: the planner's voxel size [m]
  max_range: 3.5        # rays longer than this carve free space only [m]
  pad_levels: 1
  self_distance: 0.03   # map and scan points this close to the robot's surface are the robot's own [m]
  self_padding: 0.02    # no occupied voxel may meet the robot's shapes grown by this [m]
  map: depth            # what the map was made from: depth or mesh (robot.register's defaults for it)
  map_error: 0.005      # RMS error of the map itself at the robot [m] (raw depth's range bias; a mesh's field)
  on_doubt: fail        # a doubtful registration fails the run (warn: goes on, flagged in the report)
  attached: free           # what touches the arm and nothing else (its leftover points, a tool): free, warn or keep
  zones: ../cells/demo_zones.yaml
  edits: ../cells/demo_edits.yaml
inputs:
  cloud: cleaned map, z up, map frame (referencing)
  register_map: the cloud the robot is found in (the cleaned map, or a few depth frames in cell_mesh_frames.yaml)
  robot_cloud: the robot's sampled surface in its base frame (robot.model)
  robot: the posed robot (robot.model), for its own volume
  seed: the seed hologram's pose (robot.seed)
  scans: the fuser's scans, z up, map frame (mapping.depth_fuser, then filter.transform)
outputs:
  transform: register.transform
  cloud: to_base.cloud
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
    inputs: {cloud: graph.cloud, scans: graph.scans, transform: register.transform, robot_cloud: graph.robot_cloud}
    params: {distance: "${self_distance}"}
  - id: to_base
    type: filter.transform
    inputs: {cloud: self.cloud, scans: self.scans, transform: register.transform}   # into the robot base
  - id: build
    type: occupancy.build
    inputs: {scans: to_base.scans}
    params: {mode: raycast, leaf: "${leaf}", max_range: "${max_range}", keep_radius: "${reach}"}
  - id: finish
    include: finish.yaml
    params: {reach: "${reach}", attached: "${attached}", pad_levels: "${pad_levels}", self_padding: "${self_padding}", zones: "${zones}", edits: "${edits}"}
    inputs: {occupancy: build.occupancy, robot: graph.robot}
