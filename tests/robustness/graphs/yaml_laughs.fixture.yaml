# Nested aliases beyond the budget (10^6 YAML nodes) are refused at the alias that crosses it, before the graph is
# walked: validate took 100% CPU until killed at 30 s before (issue 28).
graph: yaml_laughs.yaml
command: validate
expect:
  exit: 2
  error: "yaml_laughs.yaml:13:10: error: alias '*f' (597871 nodes) expands the document beyond 1000000 YAML nodes (the alias budget): aliases nested in aliases multiply; write the values out, or share less"
