graph: read_stats_write.yaml
expect:
  metrics:
    read.points: {equals: 209280}
    read.nan_dropped: {equals: 97920}
    read.format: {equals: binary_compressed}
    stats.points: {equals: 209280}
    stats.has_normals: {equals: 0}
    pcd.points: {equals: 209280}
    ply.points: {equals: 209280}
  files: [table.pcd, table.ply, table.xyz, run-report.json]
