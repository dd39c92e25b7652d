# strtod reads hexadecimal; a graph author would not mean 16 by 0x10.
graph: real_params.yaml
command: validate
set:
  leaf: "0x10"
expect:
  exit: 2
  error: "real_params.yaml:14:20: error: parameter 'leaf' of node 'voxel' (filter.voxel_grid) must be a number, got '0x10'"
