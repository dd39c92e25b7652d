graph: range_bias_auto_no_floor.yaml
expect:
  metrics:
    fuse.range_calibration: {equals: "skipped (no floor seen: 0 pixels lie in the densest 3 cm band more than 1 m below the headset (median height 0.00 m along up [0, 1, 0]), 2000 needed)"}
    fuse.range_bias_centre: {equals: 0.0}
    write.points: {equals: 96}
  stderr_contains:
    - "warning mapping.depth_fuser: calibrate_range auto: going on uncalibrated: no floor seen: 0 pixels"
  files: [cloud.pcd]
