graph: wrong_param_type.yaml
expect:
  exit: 2
  error: "wrong_param_type.yaml:5:54: error: parameter 'allow_empty' of node 'read' (io.read_cloud) must be true or false, got 'sometimes'"
