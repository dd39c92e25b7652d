# expect: file_points.fixture.yaml:6:15: points of table.pcd = 209280, expected 1000 ± 0
graph: ../graphs/good/read_write.yaml
expect:
  files:
    - path: table.pcd
      points: {near: 1000, tol: 0}
