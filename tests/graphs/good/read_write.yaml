cellmap: 1
description: Reads PCL's organized table scene (binary_compressed PCD), summarises and writes it through a shared sub-graph.
params:
  data: ../../../tests/data
  cloud: ${data}/clouds/pcl-test/table_scene_mug_stereo_textured.pcd
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${cloud}"}
  - id: summary
    include: ../common/summarise.yaml
    params: {file: table.pcd}
    inputs: {cloud: read.cloud}
  - id: again
    type: io.cloud_stats
    inputs: {cloud: summary.cloud}
