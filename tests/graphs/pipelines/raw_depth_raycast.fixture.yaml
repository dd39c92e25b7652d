graph: raw_depth_raycast.yaml
expect:
  metrics:
    sim.frames: {equals: 30}
    zup.scans: {equals: 30}
    self.scan_points_removed: {min: 37000, max: 47000, measured: 42172}
    build.occupied: {min: 4500, max: 5600, measured: 5045}
    build.free: {min: 30000, max: 36700, measured: 33331}
    build.cropped_cells: {min: 128000, max: 156000, measured: 142239}
    voxels.cuboid.truth: {equals: 144}
    # The ray-cast map on 30 frames; every figure is deterministic (the same with --jobs 1 and 2).
    voxels.cuboid.fp: {min: 90, max: 135, measured: 113}
    voxels.cuboid.fn_reachable: {equals: 0}
    voxels.fn_hidden: {min: 15, max: 25, measured: 20}
  files:
    - path: raycast.bt
      # read by liboctomap itself: the occupied voxels build.occupied reports
      voxels: {min: 4000, max: 6000, measured: 5045}
