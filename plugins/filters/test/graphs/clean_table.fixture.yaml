graph: clean_table.yaml
expect:
  metrics:
    read.points: {equals: 209280}
    voxel.points_out: {equals: 10058}
    outliers.points_out: {equals: 10058}
    stat.points_out: {min: 9500, max: 9900}
    smooth.too_few_neighbors: {equals: 0}
    smooth.rms_displacement: {min: 0.0002, max: 0.001}
    planes.planes: {equals: 1}
    planes.plane_0_inliers: {min: 8000, max: 9721}
    merge.points_out: {equals: 19442}
  files: [clean.pcd, run-report.json]
