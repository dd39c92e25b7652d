cellmap: 1
description: PCL's cube.ply as a mesh, written as OBJ and binary STL.
params:
  data: ../../../../../tests/data
nodes:
  - id: read
    type: io.read_mesh
    params: {path: "${data}/clouds/pcl-test/cube.ply"}
  - id: obj
    type: io.write_mesh
    inputs: {mesh: read.mesh}
    params: {path: cube.obj}
  - id: stl
    type: io.write_mesh
    inputs: {mesh: read.mesh}
    params: {path: cube.stl, encoding: binary}
