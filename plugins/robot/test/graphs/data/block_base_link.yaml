# Every voxel around the UR5 occupied: the hardest map for robot.clear_self (robot base frame).
frame: base_link
edits:
  - {op: fill_box, min: [-0.5, -0.5, -0.1], max: [0.9, 0.5, 1.0]}
