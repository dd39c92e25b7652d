# expect: drifted.fixture.yaml:6:18: read.points = 209280 drifted from the measured 400000 by more than its margin 100000: measure again (cellmap check --measure) and set its bounds near the new value
# Within its one-sided bound, but far from what the fixture says the code gives.
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.points: {max: 500000, measured: 400000}
