# The robot standing on the floor, a cuboid beside its reach and a crate behind it. Robots up to about 0.8 m of
# reach (corpus "small"); the robot's base frame at the cell origin, the arm reaching along +x.
name: corpus_floor
floor: {size: [7, 7], center: [0.3, 0], thickness: 0.05}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.55, -0.6, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.8, 0.9, 0], yaw: -10}
robot: {position: [0, 0, 0], yaw: 0, stand: foot}
