cellmap: 1
description: >
  A data folder and a cloud built from it, in a folder below the one the run starts in. A relative --set of the
  folder is the user's path from where they typed it, so the derived cloud must be read from there, not from a
  same-named folder beside this graph (derived_set_data/ here is that decoy: 5 points, not the user's 3).
params:
  data: ../../../data
  cloud: ${data}/clouds/pcl-test/bunny.pcd
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${cloud}"}
