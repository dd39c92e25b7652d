graph: unknown_type.yaml
expect:
  exit: 2
  error: "unknown_type.yaml:4:11: error: unknown node type 'io.read_clod' (did you mean 'io.read_cloud'?)"
