# An alias inside the node it names is refused at the alias, before the graph is walked: validate died of a stack
# overflow before (exit 139; issue 28, the graph fuzz target's finding of session 11).
graph: yaml_recursive_alias.yaml
command: validate
expect:
  exit: 2
  error: "yaml_recursive_alias.yaml:6:24: error: alias '*box' lies inside the node it names: the document would be infinite (a recursive alias); write the value out"
