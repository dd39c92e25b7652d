cellmap: 1
description: A replay with a fault the server does not know.
nodes:
  - id: recording
    type: mapping.read_stream_recorder
    params: {folder: .}
  - id: replay
    type: hl2ss.replay
    inputs: {depth: recording.depth}
    params: {port: 0, mesh_port: 0, faults: "drop@2,flood@3"}
