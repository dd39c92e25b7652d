cellmap: 1
description: >
  replay.yaml with a spatial-mapping mesh served as one surface on mesh_port (`cellmap replay RECORDING --mesh M`).
params:
  recording: ../../cellmap-out/demo/cell/recording
  mesh: ../../cellmap-out/demo/cell/spatial_mesh.obj
  port: 3805
  mesh_port: 3813
  rate: 0
  loops: 1
  linger: 2
  faults: none
nodes:
  - id: recording
    type: mapping.read_stream_recorder
    params: {folder: "${recording}"}
  - id: mesh
    type: io.read_mesh
    params: {path: "${mesh}"}
  - id: serve
    include: common/serve.yaml
    inputs: {depth: recording.depth, mesh: mesh.mesh}
    params: {port: "${port}", mesh_port: "${mesh_port}", rate: "${rate}", loops: "${loops}", linger: "${linger}",
             faults: "${faults}"}
