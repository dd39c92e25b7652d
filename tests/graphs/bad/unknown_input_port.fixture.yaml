graph: unknown_input_port.yaml
expect:
  exit: 2
  error: "unknown_input_port.yaml:8:14: error: unknown input port 'clouds' on io.cloud_stats (did you mean 'cloud'?)"
