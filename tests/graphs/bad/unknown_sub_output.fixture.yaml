graph: unknown_sub_output.yaml
expect:
  exit: 2
  error: "unknown_sub_output.yaml:11:21: error: sub-graph 'summary' has no output 'clod' (did you mean 'cloud'?)"
