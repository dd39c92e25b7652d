graph: raw_depth_raycast.yaml
expect:
  metrics:
    sim.frames: {equals: 30}
    zup.scans: {equals: 30}
    self.scan_points_removed: {min: 1000}
    build.occupied: {min: 1000}
    build.free: {min: 10000}
    build.cropped_cells: {min: 10000}
    voxels.cuboid.truth: {min: 100, max: 200}
    # Measured 97 and 2 (the marking pipeline on the same 30 frames: 82 and 14).
    voxels.cuboid.fp: {max: 130}
    voxels.cuboid.fn_reachable: {max: 10}
  files: [raycast.bt]
