cellmap: 1
description: Reads a cube, moves it by one metre in x with the example plugin, and writes it.
params:
  cloud: ../../../tests/data/cube.xyz
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${cloud}"}
  - id: move
    type: example.translate
    inputs: {cloud: read.cloud}
    params: {offset: [1, 0, 0]}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: move.cloud}
  - id: write
    type: io.write_cloud
    inputs: {cloud: move.cloud}
    params: {path: moved.pcd}
