cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: crop
    type: filter.crop
    inputs: {cloud: read.cloud}
    params: {min: [0, 0]}
