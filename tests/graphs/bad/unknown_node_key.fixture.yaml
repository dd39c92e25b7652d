graph: unknown_node_key.yaml
expect:
  exit: 2
  error: "unknown_node_key.yaml:6:5: error: unknown node key 'docs' (did you mean 'doc'?)"
