cellmap: 1
description: >
  hl2ss.replay with its parameters, for replay.yaml and replay_mesh.yaml (which wire the mesh).
inputs:
  depth: the recording
  mesh: the spatial-mapping mesh (optional)
params:
  port: 3805
  mesh_port: 3813
  rate: 0
  loops: 1
  linger: 2
  faults: none
nodes:
  - id: replay
    type: hl2ss.replay
    inputs: {depth: graph.depth, mesh: graph.mesh}
    params: {port: "${port}", mesh_port: "${mesh_port}", rate: "${rate}", loops: "${loops}", linger: "${linger}",
             faults: "${faults}"}
