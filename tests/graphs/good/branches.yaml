cellmap: 1
description: Two independent branches from one reader; they run in parallel.
params:
  data: ../../../tests/data
nodes:
  - id: bunny
    type: io.read_cloud
    params: {path: "${data}/clouds/pcl-test/bunny.pcd"}
  - id: milk
    type: io.read_cloud
    params: {path: "${data}/clouds/pcl-test/milk.pcd"}
  - id: bunny_stats
    type: io.cloud_stats
    inputs: {cloud: bunny.cloud}
  - id: milk_stats
    type: io.cloud_stats
    inputs: {cloud: milk.cloud}
  - id: bunny_out
    type: io.write_cloud
    inputs: {cloud: bunny_stats.cloud}
    params: {path: bunny.ply, encoding: ascii}
