graph: include_long_name.yaml
command: validate
expect:
  exit: 2
  error_contains: "include_long_name.yaml:5:14: error: included graph '"
  stderr_contains: ["nnnn.yaml' cannot be opened: File name too long"]
