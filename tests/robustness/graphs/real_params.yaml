cellmap: 1
description: Three real parameters fed from graph parameters, so --set can put any text into them.
params:
  leaf: 0.05
  x: 0
  joint: 0
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: voxel
    type: filter.voxel_grid
    inputs: {cloud: read.cloud}
    params: {leaf: "${leaf}"}
  - id: move
    type: filter.transform
    inputs: {cloud: voxel.cloud}
    params: {translation: ["${x}", 0, 0]}
