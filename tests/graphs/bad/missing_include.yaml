cellmap: 1
nodes:
  - id: summary
    include: ../common/summarize.yaml
