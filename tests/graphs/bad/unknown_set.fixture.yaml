graph: ../good/read_write.yaml
set:
  clod: x.pcd
expect:
  exit: 2
  error: "--set clod: error: the graph ../good/read_write.yaml has no parameter 'clod' (did you mean 'cloud'?)"
