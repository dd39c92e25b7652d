# The robot on a riser its URDF does not hold: a 0.08 x 0.08 m block 4 cm high, narrower than the base, so the
# base stands 4 cm above the floor with the floor seen around it (a machined adapter, the spacer under a mobile
# base's chassis). Otherwise floor.yaml: the support found under the foot is the floor, which the robot does not
# stand on (robot.register's max_support_gap).
name: corpus_riser
floor: {size: [7, 7], center: [0.3, 0], thickness: 0.05}
objects:
  - {name: riser, type: box, size: [0.08, 0.08, 0.04], position: [0, 0, 0]}
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.55, -0.6, 0], yaw: 15}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.8, 0.9, 0], yaw: -10}
robot: {position: [0, 0, 0.04], yaw: 0, stand: foot}
