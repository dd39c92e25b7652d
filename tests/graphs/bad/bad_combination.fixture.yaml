graph: bad_combination.yaml
# Each value is in range; the constructor refuses the combination, at the parameter it names.
expect:
  exit: 2
  error: "bad_combination.yaml:9:35: error: node 'crop' (filter.crop): box max is below min on some axis"
