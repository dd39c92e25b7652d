graph: wrong_param_type.yaml
expect:
  exit: 2
  error: "wrong_param_type.yaml:5:51: error: parameter 'drop_nan' of node 'read' (io.read_cloud) must be true or false, got 'sometimes'"
