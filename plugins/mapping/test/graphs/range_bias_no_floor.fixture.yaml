graph: range_bias_no_floor.yaml
expect:
  exit: 1
  error_contains: "calibrate_range floor: no floor seen: 0 pixels lie in the densest 3 cm band more than 1 m below the headset (median height 0.00 m along up [0, 1, 0]), 2000 needed; set range_offset and range_edge from a calibration instead"
  nothing_written: true
