graph: coverage_frames.yaml
# The seed (base -> map) given where the registration's map -> base belongs.
set:
  wire: seed
expect:
  exit: 1
  error_contains: "occupancy.coverage: the scans are in frame 'map', the transform maps 'base_link' to 'map'"
  nothing_written: true
