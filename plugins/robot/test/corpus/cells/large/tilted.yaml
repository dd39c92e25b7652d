# tilted.yaml for robots of about 1.5 m reach (corpus "large"): a 1.0 m plate 0.06 m thick on a 0.6 m post; its
# top face centre (0.03, 0, 0.652).
name: corpus_tilted_large
floor: {size: [8, 8], center: [0.4, 0], thickness: 0.05}
objects:
  - {name: post, type: box, size: [0.5, 0.5, 0.6], position: [0, 0, 0]}
  - {name: plate, type: box, size: [1.0, 1.0, 0.06], position: [0, 0, 0.6], rpy: [0, 30, 0]}
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.9, -1.0, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-1.2, 1.3, 0], yaw: -10}
robot: {position: [0.03, 0, 0.652], rpy: [0, 30, 0], stand: foot}
