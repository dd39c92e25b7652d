graph: truncated_file.yaml
expect:
  exit: 1
  error_contains: "truncated: header says 10 points, data holds 3"
  nothing_written: true
