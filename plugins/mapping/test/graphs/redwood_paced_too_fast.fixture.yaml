# A release faster than 1000 times the recording is no release: refused at the value.
graph: redwood_paced.yaml
set: {pace: 1001}
expect:
  exit: 2
  error: "redwood_paced.yaml:16:13: error: parameter 'pace' of node 'read' (mapping.read_depth_folder) = 1001 is above its maximum 1000 times the recorded rate"
