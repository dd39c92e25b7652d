cellmap: 1
description: Aliases as people use them, one parameter map shared by two nodes; well inside the alias budget.
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: near
    type: filter.voxel_grid
    inputs: {cloud: read.cloud}
    params: &grid {leaf: 0.05}
  - id: again
    type: filter.voxel_grid
    inputs: {cloud: near.cloud}
    params: *grid
