cellmap: 1
description: robot.model on data/loop.urdf, a URDF with a broken tree.
nodes:
  - id: model
    type: robot.model
    params: {urdf: data/loop.urdf, use_ros_package_path: false}
