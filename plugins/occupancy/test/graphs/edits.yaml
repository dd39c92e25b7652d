frame: base_link
edits:
  - {op: add, at: [0.9, 0.9, 0.9]}
  - {op: remove, at: [0.02, 0.02, 0.02]}
  - {op: move, from: [0.61, 0.52, 0.70], to: [0.8, 0.1, 0.1]}
  - {op: fill_box, min: [1.0, 0.0, 0.0], max: [1.2, 0.2, 0.05]}
  - {op: clear_box, min: [1.1, 0.0, 0.0], max: [1.2, 0.2, 0.05]}
