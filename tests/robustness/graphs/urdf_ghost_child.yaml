cellmap: 1
description: robot.model on data/ghost_child.urdf, a URDF with a broken tree.
nodes:
  - id: model
    type: robot.model
    params: {urdf: data/ghost_child.urdf, use_ros_package_path: false}
