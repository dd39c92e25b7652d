graph: list_in_string.yaml
expect:
  exit: 2
  error: "list_in_string.yaml:7:20: error: '${folders}' is a list and cannot be part of a string"
