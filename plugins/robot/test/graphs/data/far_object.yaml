# eval.voxels needs ground truth; one box far from the robots (the fixture reads only robot_inside).
objects:
  - name: far_box
    parts:
      - {shape: box, center: [2.0, 2.0, 2.0], quaternion_xyzw: [0, 0, 0, 1], size: [0.1, 0.1, 0.1]}
