graph: bad_include.yaml
expect:
  exit: 2
  error: "bad_include.yaml:8:14: error: the graph ../common/summarise.yaml has no parameter 'fiel' (did you mean 'file'?)"
