# The five frames stand within a few centimetres of each other, looking nearly the same way: two views (two
# cells of 20 cm), so two scans hold rays and three are empty. Without the views the scans hold 16,972 points.
graph: redwood_fusion.yaml
set: {voxel: 0.01, scan_voxel: 0.05, scan_view_cell: 0.2}
expect:
  exit: 0
  metrics:
    fuse.frames: {equals: 5}
    fuse.scan_views: {equals: 2}
    fuse.scan_points: {min: 6000, max: 7500, measured: 6764}
