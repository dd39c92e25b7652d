graph: coverage_frames.yaml
# Scans in the map frame and a robot in its base frame: the transform between them is missing.
expect:
  exit: 1
  error_contains: "occupancy.coverage: the scans are in frame 'map', the robot's base is 'base_link': wire the map -> base transform"
  nothing_written: true
