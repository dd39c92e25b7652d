# The robot hanging upside down from a gantry's plate (its mounting face 2.0 m up, on two posts), the cuboid on a
# bench under its reach and a crate beside it. Robots up to about 0.8 m of reach (corpus "small").
name: corpus_ceiling
floor: {size: [7, 7], center: [0, 0], thickness: 0.05}
tables:
  - {name: bench, position: [0.5, -0.3, 0], size: [0.6, 0.6, 0.8]}
objects:
  - {name: plate, type: box, size: [0.8, 0.8, 0.05], position: [0, 0, 2.0]}
  - {name: post1, type: bar, from: [0.4, 0.4, 0], to: [0.4, 0.4, 2.0], width: 0.08}
  - {name: post2, type: bar, from: [-0.4, -0.4, 0], to: [-0.4, -0.4, 2.0], width: 0.08}
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.55, -0.35, 0], yaw: 15, on: bench}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.8, 0.9, 0], yaw: -10}
robot: {position: [0, 0, 2.0], rpy: [180, 0, 0], stand: foot}
