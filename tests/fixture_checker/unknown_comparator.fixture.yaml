# expect: unknown_comparator.fixture.yaml:6:32: error: unknown key 'maximum' in the expectation for metric 'read.points' (known: equals, min, max, near, tol, measured, spread)
# A misspelled comparator used to pass whatever the run gave.
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.points: {measured: 5, maximum: 5}
