cellmap: 1
description: >
  A TUM RGB-D layout (depth.txt, groundtruth.txt with quaternions, depth PNGs) read by mapping.read_tum and released
  as recorded (`pace`), as a live source would release it to `cellmap live`; pace 0 publishes every frame at once.
  No sequence of that layout ships (tests/data holds one frame): live_replay.sh writes one from the Redwood frames.
params:
  folder: ~                # the sequence folder
  depth_scale: 0.001       # metres per depth unit (TUM's own sequences: 0.0002)
  pace: 1
nodes:
  - id: read
    type: mapping.read_tum
    params: {folder: "${folder}", depth_scale: "${depth_scale}", pace: "${pace}"}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
    params: {min_range: 0.3, max_range: 5.0}
