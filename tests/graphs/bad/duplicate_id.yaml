cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: read
    type: io.cloud_stats
    inputs: {cloud: read.cloud}
