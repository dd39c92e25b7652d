cellmap: 1
nodes:
  - id: mesh
    type: io.read_mesh
    params: {path: ../../data/tetra.obj}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: mesh.mesh}
