# expect: no_measured.fixture.yaml:5:18: error: the bounds for metric 'read.points' need 'measured' (the value the code gave when they were set)
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.points: {min: 1, max: 307200}
