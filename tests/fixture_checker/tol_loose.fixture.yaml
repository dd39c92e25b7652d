# expect: tol_loose.fixture.yaml:5:18: error: tol 100000 for metric 'read.points' is looser than 25% of 209280
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.points: {near: 209280, tol: 100000}
