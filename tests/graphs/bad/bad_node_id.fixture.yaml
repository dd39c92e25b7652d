graph: bad_node_id.yaml
expect:
  exit: 2
  error: "bad_node_id.yaml:3:9: error: node id '2nd read' must start with a letter or _ and hold only letters, digits, _ and -"
