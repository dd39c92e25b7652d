graph: wrong_port_type.yaml
expect:
  exit: 2
  error: "wrong_port_type.yaml:8:21: error: input 'cloud' of node 'stats' (io.cloud_stats) takes cloud, but 'mesh.mesh' gives mesh"
