cellmap: 1
description: The UR5 from example-robot-data, posed and sampled.
params:
  data: ../../../../tests/data
nodes:
  - id: model
    type: robot.model
    params:
      urdf: "${data}/robots/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
      packages: {example-robot-data: "${data}/robots/example-robot-data"}
      joints: {shoulder_lift_joint: -1.2, elbow_joint: 1.0}
      base_frame: base_link
      density: 10000
