graph: unconnected_input.yaml
expect:
  exit: 2
  error: "unconnected_input.yaml:3:9: error: required input 'cloud' (cloud) of node 'stats' (io.cloud_stats) is not connected"
