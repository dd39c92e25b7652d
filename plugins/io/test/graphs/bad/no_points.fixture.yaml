# POINTS 0: nothing to map.
graph: no_points.yaml
expect:
  exit: 1
  error_contains: "data/no_points.pcd: holds no points: nothing to map"
  nothing_written: true
