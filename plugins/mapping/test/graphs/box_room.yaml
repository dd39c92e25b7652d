cellmap: 1
description: A small hand-written OBJ room sampled at 2000 points per square metre.
params:
  density: 2000
nodes:
  - id: read
    type: io.read_mesh
    params: {path: box_room.obj}
  - id: sample
    type: mapping.mesh_sampler
    inputs: {mesh: read.mesh}
    params: {mode: density, density: "${density}", seed: 7, normals: face}
  - id: write
    type: io.write_cloud
    inputs: {cloud: sample.cloud}
    params: {path: room.pcd}
