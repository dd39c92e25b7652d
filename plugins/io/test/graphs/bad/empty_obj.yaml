cellmap: 1
description: An OBJ with no vertex and no face, read as a mesh and written.
nodes:
  - id: read
    type: io.read_mesh
    params: {path: ../data/empty.obj}
  - id: write
    type: io.write_mesh
    inputs: {mesh: read.mesh}
    params: {path: mesh.obj}
