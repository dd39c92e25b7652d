cellmap: 1
description: >
  robot.clear_self on real robots' meshes (the UR5's visual COLLADA meshes, the Panda's visual COLLADA meshes,
  with open parts), in a map whose every voxel around the robot is occupied; eval.voxels' robot_inside (ray
  parity, not the kit's shape test) counts the voxels left inside each robot's true shapes before and after.
params:
  data: ../../../../tests/data
nodes:
  - id: ur5
    type: robot.model
    params:
      urdf: "${data}/robots/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
      packages: {example-robot-data: "${data}/robots/example-robot-data"}
      geometry: visual
      joints: {shoulder_lift_joint: -1.2, elbow_joint: 1.0, wrist_1_joint: -0.9, wrist_2_joint: 0.4}
      base_frame: base_link
      density: 100
  - id: panda
    type: robot.model
    params:
      urdf: "${data}/robots/example-robot-data/robots/panda_description/urdf/panda.urdf"
      packages: {example-robot-data: "${data}/robots/example-robot-data"}
      geometry: visual
      joints: {panda_joint2: -0.5, panda_joint4: -2.0, panda_joint6: 1.5}
      density: 100
  - id: ur5_point
    type: io.read_cloud
    params: {path: data/far_point.xyz, frame: base_link}
  - id: panda_point
    type: io.read_cloud
    params: {path: data/far_point.xyz, frame: panda_link0}
  - id: ur5_build
    type: occupancy.build
    inputs: {cloud: ur5_point.cloud}
    params: {leaf: 0.05, frame: base_link}
  - id: panda_build
    type: occupancy.build
    inputs: {cloud: panda_point.cloud}
    params: {leaf: 0.05, frame: panda_link0}
  - id: ur5_edits
    type: occupancy.read_edits
    params: {path: data/block_base_link.yaml}
  - id: panda_edits
    type: occupancy.read_edits
    params: {path: data/block_panda_link0.yaml}
  - id: ur5_block
    type: occupancy.edit
    inputs: {occupancy: ur5_build.occupancy, voxel_edits: ur5_edits.voxel_edits}
  - id: panda_block
    type: occupancy.edit
    inputs: {occupancy: panda_build.occupancy, voxel_edits: panda_edits.voxel_edits}
  - id: ur5_clear
    type: robot.clear_self
    inputs: {occupancy: ur5_block.occupancy, robot: ur5.robot}
  - id: panda_clear
    type: robot.clear_self
    inputs: {occupancy: panda_block.occupancy, robot: panda.robot}
  - id: ur5_before
    type: eval.voxels
    inputs: {map: ur5_block.occupancy, robot: ur5.robot}
    params: {objects_file: data/far_object.yaml}
  - id: ur5_after
    type: eval.voxels
    inputs: {map: ur5_clear.occupancy, robot: ur5.robot}
    params: {objects_file: data/far_object.yaml}
  - id: panda_before
    type: eval.voxels
    inputs: {map: panda_block.occupancy, robot: panda.robot}
    params: {objects_file: data/far_object.yaml}
  - id: panda_after
    type: eval.voxels
    inputs: {map: panda_clear.occupancy, robot: panda.robot}
    params: {objects_file: data/far_object.yaml}
