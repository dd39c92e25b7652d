# expect: output file tabel.pcd is missing or empty
graph: ../graphs/good/read_write.yaml
expect:
  files: [table.pcd, tabel.pcd]
