graph: coverage_frames.yaml
# A grid of 8.5e10 cells would take terabytes: refused before it is made.
set:
  wire: huge
expect:
  exit: 1
  error_contains: "occupancy.coverage: reach 20 m and max_distance 3 m at leaf 0.01 m make a grid of"
  nothing_written: true
