graph: unknown_top_key.yaml
expect:
  exit: 2
  error: "unknown_top_key.yaml:2:1: error: unknown top-level key 'descripton' (did you mean 'description'?)"
