graph: ../good/read_write.yaml
# --set values are read as YAML; one that does not parse is refused before the graph is read.
set:
  cloud: "[1,"
expect:
  exit: 2
  error: "error: --set cloud=[1,: not a YAML value: end of sequence flow not found"
