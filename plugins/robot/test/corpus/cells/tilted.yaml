# The robot on a mount plate tilted 30 deg about y (a welding or painting cell's inclined base), on a 0.55 m post;
# the cuboid on the floor beside its reach. The plate's top face centre is where its bottom face's centre,
# (0, 0, 0.55), moves by the plate's 0.05 m thickness along the turned z: (0.025, 0, 0.5933).
name: corpus_tilted
floor: {size: [7, 7], center: [0.3, 0], thickness: 0.05}
objects:
  - {name: post, type: box, size: [0.3, 0.3, 0.55], position: [0, 0, 0]}
  - {name: plate, type: box, size: [0.6, 0.6, 0.05], position: [0, 0, 0.55], rpy: [0, 30, 0]}
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.55, -0.6, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.8, 0.9, 0], yaw: -10}
robot: {position: [0.025, 0, 0.5933], rpy: [0, 30, 0], stand: foot}
