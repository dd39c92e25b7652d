cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: [../../data/cube.xyz]
