graph: missing_required_param.yaml
expect:
  exit: 2
  error: "missing_required_param.yaml:3:9: error: required parameter 'path' of node 'read' (io.read_cloud) is not set"
