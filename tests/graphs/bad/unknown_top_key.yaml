cellmap: 1
descripton: a misspelt top-level key
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
