cellmap: 1
description: robot.model on data/loop_no_root.urdf, a URDF with a broken tree.
nodes:
  - id: model
    type: robot.model
    params: {urdf: data/loop_no_root.urdf, use_ros_package_path: false}
