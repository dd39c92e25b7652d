graph: below_minimum.yaml
expect:
  exit: 2
  error: "below_minimum.yaml:9:26: error: parameter 'min_points' of node 'voxel' (filter.voxel_grid) = 0 is below its minimum 1"
