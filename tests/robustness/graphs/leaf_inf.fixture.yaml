# --set leaf=inf: refused at validation with the parameter's line, nothing run.
graph: real_params.yaml
command: validate
set:
  leaf: "inf"
expect:
  exit: 2
  error: "real_params.yaml:14:20: error: parameter 'leaf' of node 'voxel' (filter.voxel_grid) must be a finite number, got 'inf'"
