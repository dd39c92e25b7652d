# The robot on the floor with its back 0.3 m from a wall (the floor's x_min edge at x = -0.5), the cuboid beside
# its reach. The walk stays in front of the wall (simulate.sh: arc 150 deg about +x).
name: corpus_wall
floor: {size: [5, 6], center: [2.0, 0], thickness: 0.05}
walls: {height: 2.5, thickness: 0.1, sides: [x_min]}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.55, -0.6, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [0.2, 1.1, 0], yaw: -10}
robot: {position: [0, 0, 0], yaw: 0, stand: foot}
