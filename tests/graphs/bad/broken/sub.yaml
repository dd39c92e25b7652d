cellmap: 1
nodes: [
