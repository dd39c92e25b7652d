cellmap: 1
description: PCL's organized table scene (binary_compressed, NaNs dropped) through stats to PCD and PLY.
params:
  data: ../../../../../tests/data
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${data}/clouds/pcl-test/table_scene_mug_stereo_textured.pcd"}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: read.cloud}
  - id: pcd
    type: io.write_cloud
    inputs: {cloud: stats.cloud}
    params: {path: table.pcd, encoding: binary_compressed}
  - id: ply
    type: io.write_cloud
    inputs: {cloud: stats.cloud}
    params: {path: table.ply, encoding: ascii}
  - id: xyz
    type: io.write_cloud
    inputs: {cloud: stats.cloud}
    params: {path: table.xyz}
