graph: type_and_include.yaml
expect:
  exit: 2
  error: "type_and_include.yaml:7:11: error: a node has either 'type' or 'include', not both"
