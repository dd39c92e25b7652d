cellmap: 1
nodes:
  - id: inner
    include: cycle_include/inner.yaml
