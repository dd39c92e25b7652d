cellmap: 1
description: robot.model with geometry collision (the default) on data/visual_only.urdf, whose links declare only visual geometry.
nodes:
  - id: model
    type: robot.model
    params: {urdf: data/visual_only.urdf, use_ros_package_path: false}
