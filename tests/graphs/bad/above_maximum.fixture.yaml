graph: above_maximum.yaml
expect:
  exit: 2
  error: "above_maximum.yaml:9:20: error: parameter 'leaf' of node 'voxel' (filter.voxel_grid) = 500 is above its maximum 100 m"
