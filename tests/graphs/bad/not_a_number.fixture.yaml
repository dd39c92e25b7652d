graph: not_a_number.yaml
expect:
  exit: 2
  error: "not_a_number.yaml:9:20: error: parameter 'leaf' of node 'voxel' (filter.voxel_grid) must be a number, got '1cm'"
