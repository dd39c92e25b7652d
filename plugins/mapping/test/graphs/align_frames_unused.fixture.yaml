graph: align_frames_unused.yaml
expect:
  exit: 2
  error_contains: "align_frames_unused.yaml:10:28: error: node 'fuse' (mapping.depth_fuser): align_frames 20 is set and align is none: it limits the joint alignment's frames"
  nothing_written: true
