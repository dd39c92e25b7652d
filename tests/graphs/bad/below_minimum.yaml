cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: voxel
    type: filter.voxel_grid
    inputs: {cloud: read.cloud}
    params: {min_points: 0}
