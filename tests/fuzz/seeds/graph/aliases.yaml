cellmap: 1
params:
  box: &box [0, 0, 0]
  more: &more [*box, *box, *box]
  most: [*more, *more, *more]
nodes:
  - id: read
    type: io.read_cloud
    params: &p {path: in.pcd}
  - id: read2
    type: io.read_cloud
    params: *p
  - id: write
    type: io.write_cloud
    params: {path: out.pcd}
    inputs: {cloud: [read.cloud, read2.cloud]}
