# `rate` times a paced release: with pace 0 (all at once) a rate someone gives would do nothing. The graph's own
# `rate: 30`, only passed on, may stand with pace 0 (docs/graphs.md): here it is given with --set.
graph: redwood_paced.yaml
set: {pace: 0, rate: 30}
expect:
  exit: 2
  error: "redwood_paced.yaml:17:13: error: node 'read' (mapping.read_depth_folder): parameter 'rate' times a paced release: it is read only with pace above 0"
