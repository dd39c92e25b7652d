edits:
  - {op: add, at: [0, 0, 0]}
  - {op: grow, at: [1, 1, 1]}
