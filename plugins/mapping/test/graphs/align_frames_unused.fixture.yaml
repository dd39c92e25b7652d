graph: align_frames_unused.yaml
expect:
  exit: 2
  error_contains: "align_frames_unused.yaml:10:28: error: node 'fuse' (mapping.depth_fuser): align_frames 20 is set and align is none: it limits the joint alignment's frames; with align none, set align_frames to 0 too (cell_mesh_frames.yaml sets 10)"
  nothing_written: true
