# expect: bad_exit.fixture.yaml:4:9: error: exit must be a whole number, got 'zero'
graph: ../graphs/good/read_write.yaml
expect:
  exit: zero
