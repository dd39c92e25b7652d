cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: summary
    type: io.cloud_stats
    include: ../common/summarise.yaml
    inputs: {cloud: read.cloud}
