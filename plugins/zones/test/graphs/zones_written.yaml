frame: "base_link"
zones:
  - name: "fence"
    kind: keep_out
    shape: box
    position: [1.2, 0, 0.5]
    orientation: [0, 0, 0.7071067811865477, 0.7071067811865475]
    size: [0.1, 2, 1]
  - name: "pillar"
    kind: keep_out
    shape: cylinder
    position: [-0.8, 0.4, 1]
    orientation: [0, 0, 0, 1]
    radius: 0.15
    height: 2
  - name: "operator"
    kind: reduced_speed
    shape: sphere
    position: [0, -1, 1]
    orientation: [0, 0, 0, 1]
    radius: 0.6
    speed_limit: 0.25
  - name: "cell_area"
    kind: monitoring
    shape: prism
    position: [0, 0, 0]
    orientation: [0, 0, 0.14943813247359922, 0.9887710779360422]
    polygon: [[0, 0], [1.5, 0], [1.8, 1], [0.2, 1.4]]
    z_min: 0
    z_max: 2.2
  - name: "floor"
    kind: keep_out
    shape: half_space
    position: [0, 0, 0]
    orientation: [0, 0, 0, 1]
    normal: [0, 0, 1]
    offset: -0.02
  - name: "tabletop"
    kind: allowed_contact
    shape: box
    position: [0.6, 0, 0.74]
    orientation: [0, 0, 0, 1]
    size: [0.4, 0.4, 0.04]
