graph: unknown_output_port.yaml
expect:
  exit: 2
  error: "unknown_output_port.yaml:8:21: error: unknown output port 'points' on node 'read' (io.read_cloud)"
