cellmap: 1
description: The 5 Redwood (Augmented ICL-NUIM) frames with their trajectory.log, fused.
params:
  data: ../../../../tests/data
  icp: false
  frame_step: 1
  voxel: 0
  scan_voxel: 0
  scan_view_cell: 0
nodes:
  - id: read
    type: mapping.read_depth_folder
    params:
      folder: "${data}/rgbd/redwood-icl-livingroom-5"
      trajectory: "${data}/rgbd/redwood-icl-livingroom-5/trajectory.log"
      intrinsics: "${data}/rgbd/redwood-icl-livingroom-5/camera_primesense.json"
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
    params: {min_range: 0.3, max_range: 5.0, icp: "${icp}", frame_step: "${frame_step}", voxel: "${voxel}",
             scan_voxel: "${scan_voxel}", scan_view_cell: "${scan_view_cell}"}
