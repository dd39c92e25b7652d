graph: undefined_param.yaml
expect:
  exit: 2
  error: "undefined_param.yaml:7:20: error: undefined parameter '${clod}' (did you mean 'cloud'?)"
