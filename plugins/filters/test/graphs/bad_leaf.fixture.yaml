graph: bad_leaf.yaml
expect:
  exit: 2
  error_contains: "bad_leaf.yaml:10:20: error: parameter 'leaf' of node 'voxel' (filter.voxel_grid) = 0 is below its minimum 1e-06 m"
  nothing_written: true
