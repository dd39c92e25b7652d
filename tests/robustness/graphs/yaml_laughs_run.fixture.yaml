# The same through run: refused before anything runs, nothing written.
graph: yaml_laughs.yaml
expect:
  exit: 2
  error: "yaml_laughs.yaml:13:10: error: alias '*f' (597871 nodes) expands the document beyond 1000000 YAML nodes (the alias budget): aliases nested in aliases multiply; write the values out, or share less"
  nothing_written: true
