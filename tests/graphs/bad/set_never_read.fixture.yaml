graph: set_never_read.yaml
expect:
  exit: 2
  error: "set_never_read.yaml:9:30: error: parameter 'encoding' of node 'write' (io.write_cloud) was set but is never read with these settings"
