graph: no_server.yaml
expect:
  exit: 1
  error_contains: "127.0.0.1:1: no hl2ss long-throw server answered for 0 s (127.0.0.1:1: cannot connect: Connection refused)"
