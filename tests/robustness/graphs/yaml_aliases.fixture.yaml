# Ordinary aliases are not touched by the alias budget: the graph validates.
graph: yaml_aliases.yaml
command: validate
expect:
  exit: 0
