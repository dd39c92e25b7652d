cellmap: 1
description: data/all_nan.pcd read and written; the good bunny written beside it must not be committed.
nodes:
  - id: good
    type: io.read_cloud
    params: {path: ../../../../../tests/data/clouds/pcl-test/bunny.pcd}
  - id: write_good
    type: io.write_cloud
    inputs: {cloud: good.cloud}
    params: {path: bunny.pcd}
  - id: bad
    type: io.read_cloud
    params: {path: ../data/all_nan.pcd}
  - id: write_bad
    type: io.write_cloud
    inputs: {cloud: bad.cloud}
    params: {path: out.pcd}
