graph: align_sigma_unused.yaml
expect:
  exit: 2
  error_contains: "align_sigma_unused.yaml:10:14: error: parameter 'align_sigma_rotation' of node 'fuse' (mapping.depth_fuser) was set but is never read with these settings"
  nothing_written: true
