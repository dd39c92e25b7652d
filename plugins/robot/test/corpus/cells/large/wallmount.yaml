# wallmount.yaml for robots of about 1.5 m reach (corpus "large"): the base 1.4 m up, the bench farther out.
name: corpus_wallmount_large
floor: {size: [6, 7], center: [2.4, 0], thickness: 0.05}
walls: {height: 3.0, thickness: 0.1, sides: [x_min]}
tables:
  - {name: bench, position: [0.7, -0.7, 0], size: [0.6, 0.6, 0.8]}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.7, -0.7, 0], yaw: 15, on: bench}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [0.5, 1.5, 0], yaw: -10}
robot: {position: [-0.6, 0, 1.4], rpy: [0, 90, 0], stand: foot}
