cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: reed.cloud}
