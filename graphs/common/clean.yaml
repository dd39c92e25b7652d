cellmap: 1
description: The paper's post-processing - uniform density, outliers out, MLS smoothing, planes sharpened.
params:
  leaf: 0.01            # voxel grid for a uniform density [m]
  outlier_radius: 0.05  # radius outlier removal: fewer than 9 neighbours in 5 cm go
  outlier_neighbors: 9
  mls_radius: 0.03
  planes: 3
  plane_distance: 0.01
inputs:
  cloud: the map cloud, z up
outputs:
  cloud: planes.cloud
nodes:
  - id: voxel
    type: filter.voxel_grid
    inputs: {cloud: graph.cloud}
    params: {leaf: "${leaf}"}
  - id: outliers
    type: filter.radius_outlier
    inputs: {cloud: voxel.cloud}
    params: {radius: "${outlier_radius}", min_neighbors: "${outlier_neighbors}"}
  - id: mls
    type: filter.mls
    inputs: {cloud: outliers.cloud}
    params: {radius: "${mls_radius}", order: 2}
  - id: planes
    type: filter.planes
    inputs: {cloud: mls.cloud}
    params: {max_planes: "${planes}", distance: "${plane_distance}", project_distance: "${plane_distance}", min_inliers: 2000}
