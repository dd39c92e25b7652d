cellmap: 1
description: An empty cloud allowed explicitly (allow_empty) is read and written, each step with a warning.
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../data/no_points.pcd, allow_empty: true}
  - id: write
    type: io.write_cloud
    inputs: {cloud: read.cloud}
    params: {path: empty.pcd}
