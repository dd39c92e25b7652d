graph: node_not_map.yaml
expect:
  exit: 2
  error: "node_not_map.yaml:3:5: error: a node must be a map with id and type (got 'read')"
