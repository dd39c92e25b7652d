graph: no_such_node.yaml
expect:
  exit: 2
  error: "no_such_node.yaml:8:21: error: input 'cloud' of node 'stats' (io.cloud_stats) is wired to 'reed.cloud', but there is no node 'reed' (did you mean 'read'?)"
