cellmap: 1
description: XYZ has no encodings, so a set `encoding` is never read and the graph is refused.
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../../../../tests/data/clouds/pcl-test/bunny.pcd}
  - id: write
    type: io.write_cloud
    inputs: {cloud: read.cloud}
    params: {path: bunny.xyz, encoding: ascii}
