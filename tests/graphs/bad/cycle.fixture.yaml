graph: cycle.yaml
expect:
  exit: 2
  error: "cycle.yaml:3:9: error: cycle in the graph: first -> second -> first"
