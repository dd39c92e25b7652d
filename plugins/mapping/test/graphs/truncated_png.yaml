cellmap: 1
description: Two tiny frames, the second PNG cut short inside its image data (written by the test's own script).
nodes:
  - id: read
    type: mapping.read_depth_folder
    params: {folder: truncated_png, trajectory: truncated_png/trajectory.log, fx: 30, fy: 30, cx: 15.5, cy: 11.5}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
  - id: write
    type: io.write_cloud
    inputs: {cloud: fuse.cloud}
    params: {path: cloud.pcd}
