cellmap: 1
description: robot.model on data/mesh_no_triangles.urdf (a box base, an arm link with one mesh, a flange with no geometry).
nodes:
  - id: model
    type: robot.model
    params: {urdf: data/mesh_no_triangles.urdf, use_ros_package_path: false}
