cellmap: 1
description: >
  The UR5 of tests/data/robots with its visual COLLADA meshes (95k triangles), posed as the demo's robot: a robot
  sub-graph for graphs/cell_raw_depth.yaml and cell_mesh.yaml (`--set robot=...`), for the whole-job benchmark
  on a real robot's meshes (README, "robot.clear_self").
params:
  urdf: ../../../../tests/data/robots/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf
outputs:
  robot: model.robot
  cloud: model.cloud
nodes:
  - id: model
    type: robot.model
    params:
      urdf: "${urdf}"
      packages: {example-robot-data: ../../../../tests/data/robots/example-robot-data}
      geometry: visual
      base_frame: base_link   # the URDF's root is a `world` link, joined to base_link by an identity joint
      joints: {shoulder_lift_joint: -1.2, elbow_joint: 1.0, wrist_1_joint: -0.9, wrist_2_joint: 0.4}
      density: 20000
