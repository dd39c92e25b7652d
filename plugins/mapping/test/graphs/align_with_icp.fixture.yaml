graph: align_with_icp.yaml
expect:
  exit: 2
  error_contains: "align_with_icp.yaml:10:21: error: node 'fuse' (mapping.depth_fuser): align joint and icp both correct the frames' poses: choose one"
  nothing_written: true
