graph: no_id.yaml
expect:
  exit: 2
  error: "no_id.yaml:3:5: error: node has no 'id'"
