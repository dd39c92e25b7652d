graph: redwood_fusion.yaml
set:
  icp: true
expect:
  exit: 0
  metrics:
    fuse.points: {min: 1330000, max: 1350000, measured: 1340711}
    fuse.icp_unregistered: {equals: 0}
    # The poses are ground truth: ICP may move a frame by sensor noise only (measured 5 mm, 0.08 degrees).
    fuse.icp_max_translation: {min: 0.0038, max: 0.0063, measured: 0.005044}
    fuse.icp_max_angle: {min: 0.060, max: 0.0995, measured: 0.0796}