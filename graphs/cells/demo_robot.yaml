cellmap: 1
description: The demo's robot, posed and sampled; shared by the simulator graph and the pipelines.
params:
  urdf: ../robots/cellbot/cellbot.urdf
outputs:
  robot: model.robot
  cloud: model.cloud
nodes:
  - id: model
    type: robot.model
    params:
      urdf: "${urdf}"
      joints: {shoulder_lift_joint: -1.2, elbow_joint: 1.0, wrist_1_joint: -0.9, wrist_2_joint: 0.4}
      density: 20000
