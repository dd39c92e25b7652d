cellmap: 1
description: A cloud whose data section is cut short fails at run time; the good write before it is not committed.
nodes:
  - id: good
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
  - id: write_good
    type: io.write_cloud
    inputs: {cloud: good.cloud}
    params: {path: cube.pcd}
  - id: bad
    type: io.read_cloud
    params: {path: ../../data/truncated.pcd}
  - id: stats
    type: io.cloud_stats
    inputs: {cloud: bad.cloud}
