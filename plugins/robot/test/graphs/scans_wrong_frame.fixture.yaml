graph: scans_wrong_frame.yaml
expect:
  exit: 1
  error_contains: "error: node 'register' (robot.register, scans_wrong_frame.yaml:27:9): robot.register: the scans are in frame 'world', the map in 'map': wire the scans the map was made with"
  nothing_written: true
