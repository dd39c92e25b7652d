graph: read_write.yaml
expect:
  metrics:
    read.points: {min: 1, max: 307200}
    summary/stats.points: {min: 1, max: 307200}
    again.points: {min: 1, max: 307200}
  files: [table.pcd, run-report.json]
