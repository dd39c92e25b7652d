# The robot standing on a solid pedestal (0.5 x 0.5 x 0.6 m: a table whose top is as thick as it is high, so it
# has no legs), the cuboid on the floor beside its reach.
name: corpus_pedestal
floor: {size: [7, 7], center: [0.3, 0], thickness: 0.05}
tables:
  - {name: pedestal, position: [0, 0, 0], size: [0.5, 0.5, 0.6], top_thickness: 0.6, leg_width: 0.25}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.6, -0.6, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.8, 0.9, 0], yaw: -10}
robot: {position: [0, 0, 0.6], yaw: 0, stand: foot}
