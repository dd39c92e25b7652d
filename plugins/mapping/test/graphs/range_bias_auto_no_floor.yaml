cellmap: 1
description: "The two-frame recording of recording_good_frames.yaml fused with calibrate_range auto; its 8x6 pixels of a wall hold no floor, so the fuser goes on uncalibrated."
nodes:
  - id: read
    type: mapping.read_stream_recorder
    params: {folder: recordings/good_frames, width: 8, height: 6}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
    params: {calibrate_range: auto}
  - id: write
    type: io.write_cloud
    inputs: {cloud: fuse.cloud}
    params: {path: cloud.pcd}
