# expect: output file run-report.json has no 'metrics.read.rows' (at 'read')
graph: ../graphs/good/read_write.yaml
expect:
  files:
    - path: run-report.json
      keys: {metrics.read.rows: {equals: 1}}
