cellmap: 1
params:
  data: ../../../../tests/data
nodes:
  - id: model
    type: robot.model
    params:
      urdf: "${data}/robots/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
      packages: {example-robot-data: "${data}/robots/example-robot-data"}
      joints: {elbow: 1.0}
