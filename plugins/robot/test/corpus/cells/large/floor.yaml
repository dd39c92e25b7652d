# floor.yaml for robots of about 1.5 m reach (corpus "large": the ABB IRB 2400, the KUKA KR 16): the same cell,
# its objects farther out.
name: corpus_floor_large
floor: {size: [8, 8], center: [0.4, 0], thickness: 0.05}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.9, -1.0, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-1.2, 1.3, 0], yaw: -10}
robot: {position: [0, 0, 0], yaw: 0, stand: foot}
