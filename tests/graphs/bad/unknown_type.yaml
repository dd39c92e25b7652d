cellmap: 1
nodes:
  - id: read
    type: io.read_clod
    params: {path: ../../data/cube.xyz}
