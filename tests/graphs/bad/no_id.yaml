cellmap: 1
nodes:
  - type: io.read_cloud
    params: {path: ../../data/cube.xyz}
