graph: format_version.yaml
expect:
  exit: 2
  error: "format_version.yaml:1:10: error: graph format version 2 is not supported (this runner reads 1)"
