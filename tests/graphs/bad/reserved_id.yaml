cellmap: 1
nodes:
  - id: graph
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
