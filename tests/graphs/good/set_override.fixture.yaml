graph: read_write.yaml
set:
  cloud: ../../../tests/data/clouds/pcl-test/bunny.pcd
expect:
  metrics:
    read.points: {equals: 397}
  files: [table.pcd]
