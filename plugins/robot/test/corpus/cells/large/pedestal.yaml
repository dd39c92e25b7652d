# pedestal.yaml for the large robots: a 0.9 x 0.9 x 0.5 m pedestal.
name: corpus_pedestal_large
floor: {size: [8, 8], center: [0.4, 0], thickness: 0.05}
tables:
  - {name: pedestal, position: [0, 0, 0], size: [0.9, 0.9, 0.5], top_thickness: 0.5, leg_width: 0.45}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.9, -1.0, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-1.2, 1.3, 0], yaw: -10}
robot: {position: [0, 0, 0.5], yaw: 0, stand: foot}
