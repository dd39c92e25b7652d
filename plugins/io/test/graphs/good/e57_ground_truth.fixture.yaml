graph: e57_ground_truth.yaml
expect:
  metrics:
    read.points: {equals: 30571}
    read.nan_dropped: {equals: 0}
    pcd.points: {equals: 30571}
  files: [bunny_truth.pcd, run-report.json]
