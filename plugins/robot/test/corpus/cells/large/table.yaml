# table.yaml for the large robots: a 1.6 x 1.2 m table, 0.75 m high.
name: corpus_table_large
floor: {size: [8, 8], center: [0.4, 0], thickness: 0.05}
tables:
  - {name: table, position: [0.3, 0, 0], size: [1.6, 1.2, 0.75], top_thickness: 0.05, leg_width: 0.08}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.8, -0.45, 0], on: table, yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-1.3, 1.4, 0], yaw: -10}
robot: {position: [-0.05, 0, 0.75], yaw: 0, stand: foot}
