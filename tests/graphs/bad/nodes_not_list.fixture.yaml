graph: nodes_not_list.yaml
expect:
  exit: 2
  error: "nodes_not_list.yaml:3:3: error: 'nodes' must be a list (each item: id, type, params, inputs)"
