cellmap: 1
description: A two-frame 8x6 StreamRecorder recording (recordings/long_ray, written by recordings/make_recordings.py) fused and written.
nodes:
  - id: read
    type: mapping.read_stream_recorder
    params: {folder: recordings/long_ray, width: 8, height: 6}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
  - id: write
    type: io.write_cloud
    inputs: {cloud: fuse.cloud}
    params: {path: cloud.pcd}
