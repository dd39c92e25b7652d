cellmap: 1
description: >
  Records a HoloLens 2's long-throw stream (hl2ss on the headset, or `cellmap replay`) into recording/ in the
  StreamRecorder layout; map it with cell_raw_depth.yaml --set recording=OUT/recording.
params:
  host: 127.0.0.1
  port: 3805
  frames: 0            # 0: until the stream ends
  reconnect_for: 30    # s without a frame before the capture ends
  timeout: 5           # s without data before a connection counts as stalled
nodes:
  - id: capture
    type: hl2ss.capture
    params: {host: "${host}", port: "${port}", frames: "${frames}", reconnect_for: "${reconnect_for}",
             timeout: "${timeout}", recording: recording}
