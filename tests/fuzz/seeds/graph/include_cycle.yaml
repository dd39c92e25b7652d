cellmap: 1
nodes:
  - id: a
    include: inc.yaml
#--- inc.yaml
cellmap: 1
nodes:
  - id: b
    include: inc2.yaml
#--- inc2.yaml
cellmap: 1
nodes:
  - id: c
    include: inc.yaml
