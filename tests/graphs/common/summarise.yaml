cellmap: 1
description: A shared sub-graph, included by other graphs; reports a cloud's figures and writes it.
params:
  file: cloud.pcd
inputs:
  cloud: the cloud to summarise and write
outputs:
  cloud: stats.cloud
nodes:
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: graph.cloud}
  - id: write
    type: io.write_cloud
    inputs: {cloud: stats.cloud}
    params: {path: "${file}", encoding: binary_compressed}
