graph: inputs_not_map.yaml
expect:
  exit: 2
  error: "inputs_not_map.yaml:8:13: error: 'inputs' must be a map of port: node.port (or a list of them)"
