# wall.yaml for the large robots: the wall 0.3 m behind the base (x = -0.8).
name: corpus_wall_large
floor: {size: [6, 7], center: [2.2, 0], thickness: 0.05}
walls: {height: 2.8, thickness: 0.1, sides: [x_min]}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.9, -1.0, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [0.2, 1.5, 0], yaw: -10}
robot: {position: [0, 0, 0], yaw: 0, stand: foot}
