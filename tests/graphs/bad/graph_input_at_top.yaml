cellmap: 1
nodes:
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: graph.cloud}
