# `rate` times a paced release: with pace 0 (all at once) it would do nothing.
graph: redwood_paced.yaml
set: {pace: 0}
expect:
  exit: 2
  error: "redwood_paced.yaml:17:13: error: node 'read' (mapping.read_depth_folder): parameter 'rate' times a paced release: it is read only with pace above 0"
