cellmap: 1
description: The two-frame 8x6 recording of recording_good_frames.yaml, its first `count` frames fused and written.
params:
  count: 1
nodes:
  - id: read
    type: mapping.read_stream_recorder
    params: {folder: recordings/good_frames, width: 8, height: 6}
  - id: take
    type: mapping.take_frames
    inputs: {depth: read.depth}
    params: {count: "${count}"}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: take.depth}
  - id: write
    type: io.write_cloud
    inputs: {cloud: fuse.cloud}
    params: {path: cloud.pcd}
