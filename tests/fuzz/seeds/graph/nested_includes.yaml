cellmap: 1
params: {cloud: in.pcd}
nodes:
  - id: outer
    include: inc.yaml
    params: {cloud: ${cloud}}
  - id: write
    type: io.write_cloud
    params: {path: out.pcd}
    inputs: {cloud: outer.cloud}
#--- inc.yaml
cellmap: 1
params: {cloud: x.pcd}
outputs: {cloud: inner.cloud}
nodes:
  - id: inner
    include: inc2.yaml
    params: {cloud: ${cloud}}
#--- inc2.yaml
cellmap: 1
params: {cloud: x.pcd}
outputs: {cloud: read.cloud}
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ${cloud}}
