graph: bad_description.yaml
expect:
  exit: 1
  error_contains: "bad_cell.yaml:6:11: objects[0].size: expected 3 numbers, got 2"
