graph: vector_length.yaml
expect:
  exit: 2
  error: "vector_length.yaml:9:19: error: parameter 'min' of node 'crop' (filter.crop) must have 3 numbers, got 2"
