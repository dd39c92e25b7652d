cellmap: 1
description: >-
  A parameter whose anchored list holds an alias to itself: yaml-cpp builds a node that contains itself, and the
  validator recursed on it until the stack overflowed (a segmentation fault). Found by the graph fuzz target.
params:
  box: &box [0.5, 0.5, *box]
nodes: []
