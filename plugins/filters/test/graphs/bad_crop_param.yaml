cellmap: 1
params:
  data: ../../../../tests/data
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${data}/clouds/pcl-test/milk.pcd"}
  - id: crop
    type: filter.crop
    params: {shape: box, radius: 0.5}
    inputs: {cloud: read.cloud}
