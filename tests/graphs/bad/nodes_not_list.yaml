cellmap: 1
nodes:
  read: {type: io.read_cloud}
