# expect: misspelled_equals.fixture.yaml:5:19: error: unknown key 'equal' in the expectation for metric 'read.points' (did you mean 'equals'?) (known: equals, min, max, near, tol, measured, spread)
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.points: {equal: 1}
