graph: yaml_syntax.yaml
expect:
  exit: 2
  error: "yaml_syntax.yaml:6:1: error: YAML syntax error: end of sequence flow not found"
