graph: include_folder.yaml
command: validate
expect:
  exit: 2
  error_contains: "include_folder.yaml:5:14: error: included graph '"
  stderr_contains: ["data/a_folder' is not a file"]
