graph: truncated.yaml
expect:
  exit: 1
  error_contains: "data/truncated.pcd: truncated: header says 10 points, data holds 3"
  nothing_written: true
