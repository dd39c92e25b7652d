graph: keep_between.yaml
expect:
  metrics:
    keep.points_in: {equals: 8}
    keep.points_out: {equals: 4}
    stats.points: {equals: 4}
  files: [kept.pcd]
