graph: several_wires.yaml
# io.cloud_stats's cloud port takes one wire; only multi-input ports (filter.merge's clouds) take a list.
expect:
  exit: 2
  error: "several_wires.yaml:8:14: error: input 'cloud' of node 'stats' (io.cloud_stats) takes one wire, got 2"
