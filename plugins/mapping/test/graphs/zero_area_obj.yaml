cellmap: 1
description: An OBJ whose every triangle has zero area (zero_area.obj), read and sampled as a spatial mesh would be.
nodes:
  - id: read
    type: io.read_mesh
    params: {path: zero_area.obj}
  - id: sample
    type: mapping.mesh_sampler
    inputs: {mesh: read.mesh}
  - id: write
    type: io.write_cloud
    inputs: {cloud: sample.cloud}
    params: {path: cloud.pcd}
