cellmap: 1
description: >
  robot.model on a URDF whose one visual mesh is missing: the sampled surface is link_1's visual box and, for
  base_link, its collision cylinder (said in the log), so the robot still loads as it did with collision geometry.
nodes:
  - id: model
    type: robot.model
    params: {urdf: data/missing_visual.urdf, use_ros_package_path: false, density: 1000}
