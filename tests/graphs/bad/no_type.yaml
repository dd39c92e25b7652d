cellmap: 1
nodes:
  - id: read
    params: {path: ../../data/cube.xyz}
