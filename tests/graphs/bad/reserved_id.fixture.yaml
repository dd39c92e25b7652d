graph: reserved_id.yaml
expect:
  exit: 2
  error: "reserved_id.yaml:3:9: error: node id 'graph' is reserved (it names a sub-graph's inputs)"
