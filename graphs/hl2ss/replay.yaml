cellmap: 1
description: >
  Serves a StreamRecorder recording over hl2ss's long-throw protocol on 127.0.0.1, as a HoloLens 2 running
  hl2ss would (`cellmap replay RECORDING` runs it). rate 0 keeps the recording's own timestamps.
params:
  recording: ../../cellmap-out/demo/cell/recording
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
  - id: serve
    include: common/serve.yaml
    inputs: {depth: recording.depth}
    params: {port: "${port}", mesh_port: "${mesh_port}", rate: "${rate}", loops: "${loops}", linger: "${linger}",
             faults: "${faults}"}
