cellmap: 1
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: summary
    include: ../common/summarise.yaml
