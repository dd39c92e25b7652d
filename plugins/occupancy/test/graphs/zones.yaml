frame: base_link
zones:
  - name: bar_contact
    kind: allowed_contact
    shape: box
    position: [0.3, 0.25, 0.35]
    size: [0.2, 0.2, 0.2]
  - name: fence
    kind: keep_out
    shape: prism
    polygon: [[1.0, -1.0], [1.5, -1.0], [1.5, 1.0], [1.0, 1.0]]
    z_min: 0.0
    z_max: 2.0
  - name: floor
    kind: keep_out
    shape: half_space
    normal: [0, 0, 1]
    offset: -0.01
  - name: operator
    kind: reduced_speed
    shape: cylinder
    position: [-1.0, 0.0, 1.0]
    radius: 0.5
    height: 2.0
    speed_limit: 0.25
