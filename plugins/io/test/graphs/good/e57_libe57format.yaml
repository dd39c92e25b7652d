cellmap: 1
description: E57 files written by other tools (libE57Format's own cube as double and float, las2e57's as scaled integers), read and written as XYZ for an outside check.
params:
  data: ../../../../../tests/data
  file: ColouredCubeDouble.e57
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${data}/scans/e57-libe57format/${file}"}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: read.cloud}
  - id: xyz
    type: io.write_cloud
    inputs: {cloud: stats.cloud}
    params: {path: cube.xyz}
