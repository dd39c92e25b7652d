edits:
  - {op: add, at: [0, 0, 0]}
  - {op: grow, at: [1, 1, 1]}
frame: panda_link0   # last, so the bad op keeps its line
