- id: read
  type: io.read_cloud
