cellmap: 1
nodes:
  - id: sub
    include: broken/sub.yaml
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: sub.cloud}
