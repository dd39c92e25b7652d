graph: include_cycle.yaml
# include_cycle.yaml includes cycle_include/inner.yaml, which includes include_cycle.yaml again.
# The loader names the file that closes the cycle, without a line.
expect:
  exit: 2
  error: "include_cycle.yaml: error: graph includes itself (include cycle through include_cycle.yaml)"
