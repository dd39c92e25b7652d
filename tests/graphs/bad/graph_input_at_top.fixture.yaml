graph: graph_input_at_top.yaml
# graph.X is a sub-graph's input; a graph run on its own has none.
expect:
  exit: 2
  error: "graph_input_at_top.yaml:5:21: error: 'graph.cloud' names a sub-graph input, but this graph is not included by another"
