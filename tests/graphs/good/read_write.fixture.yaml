graph: read_write.yaml
expect:
  metrics:
    read.points: {equals: 209280}
    summary/stats.points: {equals: 209280}
    again.points: {equals: 209280}
  files: [table.pcd, run-report.json]
