graph: translate.yaml
expect:
  metrics:
    move.points: {equals: 8}
    stats.points: {equals: 8}
  files: [moved.pcd]
