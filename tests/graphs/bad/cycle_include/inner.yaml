cellmap: 1
nodes:
  - id: outer
    include: ../include_cycle.yaml
