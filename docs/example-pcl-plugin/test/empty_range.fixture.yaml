# min at or above max would keep nothing: refused before anything runs, at the max parameter's line.
graph: keep_between.yaml
set:
  min: 0.5
expect:
  exit: 2
  error: "keep_between.yaml:14:44: error: node 'keep' (example_pcl.keep_between): min must be below max: nothing would be kept"
