graph: allow_empty.yaml
expect:
  exit: 0
  metrics:
    read.points: {equals: 0}
    write.points: {equals: 0}
  stderr_contains:
    - "data/no_points.pcd: no points (0 dropped as non-finite); continuing with an empty cloud (allow_empty)"
    - "empty.pcd: writing an empty cloud"
