cellmap: 1
nodes:
  - read
