cellmap: 1
description: A laser scan as E57 (libe57.org's bunny, scaled 32-bit integers) read and written as PCD, as a ground truth for eval.
params:
  data: ../../../../../tests/data
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${data}/scans/e57-bunny/bunnyInt32.e57"}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: read.cloud}
  - id: pcd
    type: io.write_cloud
    inputs: {cloud: stats.cloud}
    params: {path: bunny_truth.pcd, encoding: binary}
