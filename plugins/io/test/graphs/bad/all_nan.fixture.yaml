# An organized cloud whose every point is NaN has nothing to map: an error, not an empty output.
graph: all_nan.yaml
expect:
  exit: 1
  error_contains: "data/all_nan.pcd: every one of its 4 points has a non-finite coordinate: no point to map"
  nothing_written: true
