graph: broken_include.yaml
# One line for the broken sub-graph, none for the wires into it.
expect:
  exit: 2
  error: "broken/sub.yaml:3:1: error: YAML syntax error: end of sequence flow not found"
