graph: no_nodes.yaml
expect:
  exit: 2
  error: "no_nodes.yaml:1:1: error: graph has no 'nodes' list"
