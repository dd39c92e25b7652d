# The run's working directory is this folder; the graph is in set_relative/. --set data=derived_set_data names
# ./derived_set_data (3 points); set_relative/derived_set_data (5 points) is what a graph-relative reading would take.
graph: set_relative/graph.yaml
set:
  data: derived_set_data
expect:
  metrics:
    read.points: {equals: 3}
