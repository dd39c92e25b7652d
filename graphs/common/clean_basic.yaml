cellmap: 1
description: "Post-processing without MLS and planes, the paper's not-postprocessed case: uniform density, outliers out."
params:
  leaf: 0.01
  outlier_radius: 0.05
  outlier_neighbors: 9
inputs:
  cloud: the map cloud, z up
outputs:
  cloud: outliers.cloud
nodes:
  - id: voxel
    type: filter.voxel_grid
    inputs: {cloud: graph.cloud}
    params: {leaf: "${leaf}"}
  - id: outliers
    type: filter.radius_outlier
    inputs: {cloud: voxel.cloud}
    params: {radius: "${outlier_radius}", min_neighbors: "${outlier_neighbors}"}
