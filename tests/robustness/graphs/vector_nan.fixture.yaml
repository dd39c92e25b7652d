# A non-finite element of a vector parameter is refused like a non-finite real.
graph: real_params.yaml
command: validate
set:
  x: nan
expect:
  exit: 2
  error: "real_params.yaml:18:27: error: parameter 'translation' of node 'move' (filter.transform) must be a list of finite numbers, got a list"
