frame: base_link
zones:
  - {name: fence, kind: keep_out, shape: box, position: [1.2, 0, 0.5], orientation: [0, 0, 0.7071068, 0.7071068], size: [0.1, 2.0, 1.0]}
  - {name: pillar, kind: keep_out, shape: cylinder, position: [-0.8, 0.4, 1.0], radius: 0.15, height: 2.0}
  - {name: operator, kind: reduced_speed, shape: sphere, position: [0, -1, 1], radius: 0.6, speed_limit: 0.25}
  - {name: cell_area, kind: monitoring, shape: prism, rpy: [0, 0, 0.3], polygon: [[0, 0], [1.5, 0], [1.8, 1.0], [0.2, 1.4]], z_min: 0, z_max: 2.2}
  - {name: floor, kind: keep_out, shape: half_space, normal: [0, 0, 1], offset: -0.02}
  - {name: tabletop, kind: allowed_contact, shape: box, position: [0.6, 0, 0.74], size: [0.4, 0.4, 0.04]}
