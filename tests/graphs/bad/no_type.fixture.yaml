graph: no_type.yaml
expect:
  exit: 2
  error: "no_type.yaml:3:5: error: node 'read' has no 'type'"
