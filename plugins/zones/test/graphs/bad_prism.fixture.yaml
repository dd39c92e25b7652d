graph: bad_prism.yaml
expect:
  exit: 1
  error_contains: "bad_prism_zones.yaml:6:31: zone 'cell': polygon is not convex (turns the other way at vertex 3)"
  nothing_written: true
