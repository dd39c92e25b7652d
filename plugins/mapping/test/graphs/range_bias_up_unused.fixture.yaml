graph: range_bias_up_unused.yaml
expect:
  exit: 2
  error_contains: "range_bias_up_unused.yaml:10:18: error: node 'fuse' (mapping.depth_fuser): parameter 'up' is read only with calibrate_range: floor or auto"
  nothing_written: true
