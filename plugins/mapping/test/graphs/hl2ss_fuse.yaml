cellmap: 1
description: >-
  An 8x6 hl2ss recording (recordings/hl2ss_*, written by recordings/make_recordings.py: calibration/, frames/,
  poses.txt) fused and written; `recording` picks the variant.
params:
  recording: recordings/hl2ss_good
nodes:
  - id: read
    type: mapping.read_hl2ss
    params:
      calibration: ${recording}/calibration
      frames: ${recording}/frames
      poses: ${recording}/poses.txt
      width: 8
      height: 6
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
  - id: write
    type: io.write_cloud
    inputs: {cloud: fuse.cloud}
    params: {path: cloud.pcd}
