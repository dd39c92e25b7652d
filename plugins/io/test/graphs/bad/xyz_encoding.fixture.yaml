graph: xyz_encoding.yaml
expect:
  exit: 2
  error: "xyz_encoding.yaml:10:31: error: parameter 'encoding' of node 'write' (io.write_cloud) was set but is never read with these settings"
