cellmap: 1
description: Reads a unit cube's eight corners, keeps those with x between -0.5 and 0.5 through PCL's ConditionalRemoval, and writes them.
params:
  cloud: ../../../tests/data/cube.xyz
  min: -0.5
  max: 0.5
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${cloud}"}
  - id: keep
    type: example_pcl.keep_between
    inputs: {cloud: read.cloud}
    params: {field: x, min: "${min}", max: "${max}"}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: keep.cloud}
  - id: write
    type: io.write_cloud
    inputs: {cloud: keep.cloud}
    params: {path: kept.pcd}
