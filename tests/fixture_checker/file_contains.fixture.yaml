# expect: output file table.pcd lacks "FIELDS x y z normal_x"
graph: ../graphs/good/read_write.yaml
expect:
  files:
    - path: table.pcd
      contains: ["VERSION", "FIELDS x y z normal_x"]
