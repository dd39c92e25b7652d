cellmap: 1
description: >
  A data folder and a cloud built from it. A --set of the folder must reach the cloud's path (an integrator who
  overrides the folder must not silently read the default's files).
params:
  data: ../../data
  cloud: ${data}/clouds/pcl-test/bunny.pcd
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${cloud}"}
