# Safety zones of the demo cell, in the robot base frame, as the integrator placed them with the headset (no
# `frame:`: the robot's base frame, whatever the URDF calls it).
zones:
  - name: walkway
    kind: keep_out
    shape: box
    position: [-0.9, -1.3, 1.0]
    size: [1.2, 0.6, 2.0]
  - name: operator_station
    kind: reduced_speed
    shape: cylinder
    position: [-0.6, 0.9, 1.0]
    radius: 0.4
    height: 2.0
    speed_limit: 0.25
  - name: below_floor
    kind: keep_out
    shape: half_space
    normal: [0, 0, 1]
    offset: -0.01
  - name: cell_area
    kind: monitoring
    shape: prism
    polygon: [[-0.5, -0.9], [1.7, -0.9], [1.7, 0.9], [-0.5, 0.9]]
    z_min: 0.0
    z_max: 2.0
  - name: place_spot
    kind: allowed_contact
    shape: box
    position: [0.7, -0.15, 0.77]
    size: [0.2, 0.2, 0.06]
