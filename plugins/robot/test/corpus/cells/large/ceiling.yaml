# ceiling.yaml for robots of about 1.5 m reach (corpus "large"): the plate 2.8 m up, the bench taller.
name: corpus_ceiling_large
floor: {size: [8, 8], center: [0, 0], thickness: 0.05}
tables:
  - {name: bench, position: [0.6, -0.5, 0], size: [0.6, 0.6, 1.5]}
objects:
  - {name: plate, type: box, size: [1.0, 1.0, 0.05], position: [0, 0, 2.8]}
  - {name: post1, type: bar, from: [0.5, 0.5, 0], to: [0.5, 0.5, 2.8], width: 0.1}
  - {name: post2, type: bar, from: [-0.5, -0.5, 0], to: [-0.5, -0.5, 2.8], width: 0.1}
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.6, -0.5, 0], yaw: 15, on: bench}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-1.2, 1.3, 0], yaw: -10}
robot: {position: [0, 0, 2.8], rpy: [180, 0, 0], stand: foot}
