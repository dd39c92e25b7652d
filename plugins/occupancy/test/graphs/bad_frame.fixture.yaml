graph: bad_frame.yaml
expect:
  exit: 1
  error_contains: "occupancy.build: cloud is in frame 'map', expected 'panda_link0' (transform it first)"
  nothing_written: true
