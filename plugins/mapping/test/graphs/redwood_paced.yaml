cellmap: 1
description: >
  redwood_fusion.yaml's 5 frames released as recorded (`pace`, at the folder's `rate`), as a live source would
  release them to `cellmap live`; a batch run then publishes all of them.
params:
  data: ../../../../tests/data
  pace: 1
  rate: 30
nodes:
  - id: read
    type: mapping.read_depth_folder
    params:
      folder: "${data}/rgbd/redwood-icl-livingroom-5"
      trajectory: "${data}/rgbd/redwood-icl-livingroom-5/trajectory.log"
      intrinsics: "${data}/rgbd/redwood-icl-livingroom-5/camera_primesense.json"
      pace: "${pace}"
      rate: "${rate}"
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
    params: {min_range: 0.3, max_range: 5.0}
