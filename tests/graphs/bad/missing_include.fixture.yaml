graph: missing_include.yaml
expect:
  exit: 2
  error: "missing_include.yaml:4:14: error: included graph '../common/summarize.yaml' does not exist"
