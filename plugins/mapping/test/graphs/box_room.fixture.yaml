graph: box_room.yaml
expect:
  exit: 0
  metrics:
    sample.area: {near: 47.0, tol: 1.0e-6}
    sample.points: {equals: 94000}
    sample.triangles: {equals: 11}
    sample.degenerate_triangles: {equals: 1}
  files:
    - room.pcd
