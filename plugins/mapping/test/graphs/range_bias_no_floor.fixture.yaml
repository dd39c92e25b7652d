graph: range_bias_no_floor.yaml
expect:
  exit: 1
  error_contains: "calibrate_range floor: no floor seen: 0 pixels lie in the densest 3 cm band more than 1 m below the headset (median height 0.00 m along up [0, 1, 0]), 2000 needed; check `up` and that the walk looks at the floor within max_range, or set calibrate_range: off and give range_offset and range_edge"
  nothing_written: true
