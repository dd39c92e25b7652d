graph: params_not_map.yaml
expect:
  exit: 2
  error: "params_not_map.yaml:5:13: error: 'params' must be a map of name: value"
