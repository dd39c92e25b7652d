graph: unknown_sub_input.yaml
expect:
  exit: 2
  error: "unknown_sub_input.yaml:8:14: error: sub-graph 'summary' (../common/summarise.yaml) has no input 'clod' (did you mean 'cloud'?)"
