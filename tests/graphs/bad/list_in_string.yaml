cellmap: 1
params:
  folders: [../../data, ../../data/clouds]
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${folders}/cube.xyz"}
