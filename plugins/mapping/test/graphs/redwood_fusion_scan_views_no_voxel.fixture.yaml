# Frames left without a scan would take their points from the cloud when the cloud is the scans' points.
graph: redwood_fusion.yaml
set: {scan_view_cell: 0.2}
expect:
  exit: 2
  error: "redwood_fusion.yaml:21:59: error: node 'fuse' (mapping.depth_fuser): scan_view_cell 0.2 is set and voxel is 0: the cloud is the scans' points, which an empty scan would take from it; set voxel too (e.g. 0.01)"
