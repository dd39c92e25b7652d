cellmap: 1
nodes:
  - id: 2nd read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
