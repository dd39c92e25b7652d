cellmap: 2
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
