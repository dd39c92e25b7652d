cellmap: 1
params:
  cloud: ../../data/cube.xyz
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${clod}"}
