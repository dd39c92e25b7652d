cellmap: 1
description: A PCD whose data stops after 3 of its 10 points fails the run; the good write beside it is not committed.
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
    params: {path: ../data/truncated.pcd}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: bad.cloud}
