graph: unknown_param.yaml
expect:
  exit: 2
  error: "unknown_param.yaml:5:41: error: unknown parameter 'nans' for io.read_cloud (did you mean 'nan'?)"
