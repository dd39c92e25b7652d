graph: not_a_map.yaml
expect:
  exit: 2
  error: "not_a_map.yaml:1:1: error: a graph file must be a map with 'nodes' (got a list)"
