graph: branches.yaml
command: validate
expect:
  exit: 0
  nothing_written: true
