cellmap: 1
description: >-
  An 8x6 Redwood-layout depth folder (recordings/folder_*, written by recordings/make_recordings.py: depth/,
  trajectory.log) fused and written; `recording` picks the variant.
params:
  recording: recordings/folder_huge_png
nodes:
  - id: read
    type: mapping.read_depth_folder
    params: {folder: "${recording}", trajectory: "${recording}/trajectory.log", fx: 6, fy: 6, cx: 3.5, cy: 2.5}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
  - id: write
    type: io.write_cloud
    inputs: {cloud: fuse.cloud}
    params: {path: cloud.pcd}
