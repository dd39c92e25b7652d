# Two zones, for example.zone_boxes (one of them a box) and the out-of-tree serve test.
frame: base_link
zones:
  - name: table
    kind: keep_out
    shape: box
    position: [0.5, 0, 0.4]
    size: [0.8, 0.5, 0.8]
  - name: post
    kind: keep_out
    shape: cylinder
    position: [-0.5, 0, 1]
    radius: 0.1
    height: 2
