# riser.yaml for robots of about 1.5 m reach (corpus "large"): a 0.15 x 0.15 m block 4 cm high under the base.
name: corpus_riser_large
floor: {size: [8, 8], center: [0.4, 0], thickness: 0.05}
objects:
  - {name: riser, type: box, size: [0.15, 0.15, 0.04], position: [0, 0, 0]}
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.9, -1.0, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-1.2, 1.3, 0], yaw: -10}
robot: {position: [0, 0, 0.04], yaw: 0, stand: foot}
