graph: bad_choice.yaml
expect:
  exit: 2
  error: "bad_choice.yaml:5:49: error: parameter 'format' of node 'read' (io.read_cloud) must be one of auto|pcd|ply|xyz|obj|stl|e57, got 'pcb' (did you mean 'pcd'?)"
