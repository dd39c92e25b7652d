frame: base_link
zones:
  - name: cell
    kind: keep_out
    shape: prism
    polygon: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]
    z_min: 0
    z_max: 1
