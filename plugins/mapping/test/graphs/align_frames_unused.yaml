cellmap: 1
description: "The two-frame recording of recording_good_frames.yaml fused with align_frames given but align none, so it would do nothing."
nodes:
  - id: read
    type: mapping.read_stream_recorder
    params: {folder: recordings/good_frames, width: 8, height: 6}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
    params: {align_frames: 20}
  - id: write
    type: io.write_cloud
    inputs: {cloud: fuse.cloud}
    params: {path: cloud.pcd}
