# Every kind of check the fixture checker has, on PCL's 640x480 table scene (209280 valid points of 307200,
# deterministic).
graph: ../graphs/good/read_write.yaml
expect:
  metrics:
    read.points: {equals: 209280}
    read.nan_dropped: {min: 97000, max: 98000, measured: 97920}
  files:
    - table.pcd
    - path: table.pcd
      points: {near: 209280, tol: 0}
      contains: ["VERSION 0.7", "FIELDS x y z"]
    - path: run-report.json
      keys:
        metrics.read.points: {equals: 209280}
        status: {equals: ok}
