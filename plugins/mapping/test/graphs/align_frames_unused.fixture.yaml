# align_frames written in the node with align none: set and never read. (A graph's own default passed on through
# "${align_frames}", as cell_raw_depth.yaml's 10 reaches a cell that sets align: none, is no error: framework test
# Validator.ADefaultPassedOnNeedNotBeRead.)
graph: align_frames_unused.yaml
expect:
  exit: 2
  error_contains: "align_frames_unused.yaml:10:14: error: parameter 'align_frames' of node 'fuse' (mapping.depth_fuser) was set but is never read with these settings"
  nothing_written: true
