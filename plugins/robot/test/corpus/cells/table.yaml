# The robot standing on a table top (0.75 m) at the table's back edge, reaching over it; the cuboid on the table
# beside its reach.
name: corpus_table
floor: {size: [7, 7], center: [0.3, 0], thickness: 0.05}
tables:
  - {name: table, position: [0.25, 0, 0], size: [1.2, 0.8, 0.75], top_thickness: 0.04, leg_width: 0.05}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.6, -0.25, 0], on: table, yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.9, 1.0, 0], yaw: -10}
robot: {position: [-0.2, 0, 0.75], yaw: 0, stand: foot}
