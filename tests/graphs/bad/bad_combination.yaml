cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: crop
    type: filter.crop
    inputs: {cloud: read.cloud}
    params: {min: [0, 0, 0], max: [1, -1, 1]}
