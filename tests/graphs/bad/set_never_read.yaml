cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: write
    type: io.write_cloud
    inputs: {cloud: read.cloud}
    params: {path: cube.xyz, encoding: ascii}
