cellmap: 1
description: A capture from a port nobody listens on ends with one line, not a hang.
nodes:
  - id: capture
    type: hl2ss.capture
    params: {host: 127.0.0.1, port: 1, reconnect_for: 0, timeout: 1}
