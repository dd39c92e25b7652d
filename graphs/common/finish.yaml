cellmap: 1
description: >
  The workspace OctoMap made final, however it was built: the user's edits, padded, allowed-contact zones
  cleared, the robot's own volume cleared; written as .bt/.ot, with the zones and a MoveIt scene. Shared by
  workspace.yaml (marked from the map) and workspace_raycast.yaml (ray-cast from the scans).
params:
  pad_levels: 1
  self_padding: 0.02    # no occupied voxel may meet the robot's shapes grown by this [m]
  reach: 0              # the radius the map was cropped to about the base; pass it for a cropped map (0: none) [m]
  attached: free        # what touches the robot's arm and nothing else: free, warn or keep (robot.clear_self)
  zones: ../cells/demo_zones.yaml
  edits: ../cells/demo_edits.yaml
inputs:
  occupancy: the built OctoMap, robot base frame, at the planner's leaf size
  robot: the posed robot (robot.model), for its own volume and its base frame (the zone and edit files' frame)
outputs:
  occupancy: self_free.occupancy
  unpadded: edit.occupancy
  zones: zones.zones
nodes:
  - id: edits
    type: occupancy.read_edits
    inputs: {robot: graph.robot}
    params: {path: "${edits}"}
  - id: edit
    type: occupancy.edit
    inputs: {occupancy: graph.occupancy, voxel_edits: edits.voxel_edits}
  - id: pad
    type: occupancy.pad
    inputs: {occupancy: edit.occupancy}
    params: {levels: "${pad_levels}"}
  - id: zones
    type: zones.read
    inputs: {robot: graph.robot}
    params: {path: "${zones}"}
  - id: contact
    type: occupancy.apply_zones
    inputs: {occupancy: pad.occupancy, zones: zones.zones}
  # Last, after padding, edits and zones: the robot's own volume is free, so the planner does not start in
  # collision (the table's padding grows up into the base), and so is what moves with the arm, but not what the
  # user's edits added or what they and the zones cut off something (the sensed map, before them, tells).
  - id: self_free
    type: robot.clear_self
    inputs: {occupancy: contact.occupancy, robot: graph.robot, voxel_edits: edits.voxel_edits, sensed: graph.occupancy}
    params: {self_padding: "${self_padding}", reach: "${reach}", attached: "${attached}"}
  - id: write_bt
    type: io.write_octomap
    inputs: {map: self_free.occupancy}
    params: {path: workspace.bt}
  - id: write_ot
    type: io.write_octomap
    inputs: {map: self_free.occupancy}
    params: {path: workspace.ot}
  - id: write_zones
    type: zones.write
    inputs: {zones: zones.zones}
    params: {path: zones.yaml}
  - id: moveit
    type: zones.export_moveit
    inputs: {zones: zones.zones}
    params: {scene: zones.scene, controller: zones_controller.yaml}
