cellmap: 1
nodes:
  - id: first
    type: io.cloud_stats
    inputs: {cloud: second.cloud}
  - id: second
    type: io.cloud_stats
    inputs: {cloud: first.cloud}
