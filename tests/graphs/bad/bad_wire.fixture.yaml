graph: bad_wire.yaml
expect:
  exit: 2
  error: "bad_wire.yaml:8:21: error: a wire must be 'node.port' (got 'read')"
