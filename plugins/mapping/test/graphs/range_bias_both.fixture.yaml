graph: range_bias_both.yaml
expect:
  exit: 2
  error_contains: "range_bias_both.yaml:10:52: error: node 'fuse' (mapping.depth_fuser): range_offset is set and calibrate_range is floor: give the bias or estimate it, not both"
  nothing_written: true
