frame: base_link
edits:
  - {op: clear_box, min: [-1, -1, -1], max: [1, 1, 1]}
