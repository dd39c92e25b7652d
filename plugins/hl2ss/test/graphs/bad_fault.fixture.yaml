graph: bad_fault.yaml
expect:
  exit: 2
  error: "bad_fault.yaml:10:45: error: node 'replay' (hl2ss.replay): fault 'flood@3': expected drop, corrupt_png, stall or invalid_pose @FRAME, or calibration_size"
