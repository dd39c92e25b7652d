# expect: loose_bound.fixture.yaml:6:18: error: min 1 for metric 'read.points' is 209279 from the measured 209280, more than its margin 52320 (25% of the value, or twice a stated spread)
# The table scene has 209280 valid points: a minimum of 1 cannot catch a reader that loses nine in ten.
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.points: {min: 1, max: 307200, measured: 209280}
