graph: read_write.yaml
set:
  cloud: ../../../../shared/data/clouds/pcl-test/bunny.pcd
expect:
  metrics:
    read.points: {equals: 397}
  files: [table.pcd]
