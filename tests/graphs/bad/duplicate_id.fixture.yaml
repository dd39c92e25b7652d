graph: duplicate_id.yaml
expect:
  exit: 2
  error: "duplicate_id.yaml:6:9: error: duplicate node id 'read' (first defined at duplicate_id.yaml:3:9)"
