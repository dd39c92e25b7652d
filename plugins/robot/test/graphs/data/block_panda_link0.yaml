# Every voxel around the Panda occupied (its base frame is its URDF root, panda_link0).
frame: panda_link0
edits:
  - {op: fill_box, min: [-0.4, -0.4, -0.1], max: [0.8, 0.4, 1.2]}
