graph: missing_input_file.yaml
expect:
  exit: 2
  error: "missing_input_file.yaml:5:20: error: input file '../../data/no_such_cloud.pcd' does not exist (parameter 'path' of node 'read' (io.read_cloud))"
