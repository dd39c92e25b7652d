graph: clean_table.yaml
expect:
  metrics:
    read.points: {equals: 209280}
    voxel.points_out: {equals: 10058}
    outliers.points_out: {equals: 10058}
    stat.points_out: {min: 9500, max: 9900, measured: 9721}
    smooth.too_few_neighbors: {equals: 0}
    smooth.rms_displacement: {min: 0.00035, max: 0.00057, measured: 0.000457}
    planes.planes: {equals: 1}
    planes.plane_0_inliers: {min: 8500, max: 9150, measured: 8827}
    merge.points_out: {equals: 19442}
  files: [clean.pcd, run-report.json]
