cellmap: 1
description: A prism that is not convex is refused with the file, line and column of the vertex.
nodes:
  - id: read
    type: zones.read
    params: {path: bad_prism_zones.yaml}
  - id: write
    type: zones.write
    params: {path: never.yaml}
    inputs: {zones: read.zones}
