# The robot mounted on a wall's face (the floor's x_min edge at x = -0.5), its base axis horizontal along +x and
# 1.0 m up; the cuboid on a 0.6 m bench in front of it, a crate beside. The walk stays in front of the wall
# (simulate.sh: arc 150 deg about +x).
name: corpus_wallmount
floor: {size: [5, 6], center: [2.0, 0], thickness: 0.05}
walls: {height: 2.5, thickness: 0.1, sides: [x_min]}
tables:
  - {name: bench, position: [0.45, -0.5, 0], size: [0.5, 0.5, 0.6]}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.4, -0.5, 0], yaw: 15, on: bench}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [0.3, 1.1, 0], yaw: -10}
robot: {position: [-0.5, 0, 1.0], rpy: [0, 90, 0], stand: foot}
