cellmap: 1
params:
  data: ../../../../tests/data
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${data}/clouds/pcl-test/milk.pcd"}
  - id: voxel
    type: filter.voxel_grid
    params: {leaf: 0}
    inputs: {cloud: read.cloud}
