# An oracle written by hand, not by the code under test: sim.cell's true base pose for demo_cell.yaml
# (translation [0.570186798, -1.6, -1.64046579], R = [[0,-1,0],[0,0,1],[-1,0,0]]) moved by (3, 4, 0) mm and
# turned 1 degree about the world's y axis (R' = Ry(1 deg) R, c = cos 1 deg, s = sin 1 deg). Against the
# unmoved pose, eval.referencing must give exactly 5 mm and 1 degree.
frame: world
child_frame: base_link
matrix:
  - [-0.01745240643728351, -0.9998476951563913, 0, 0.573186798]
  - [0, 0, 1, -1.596]
  - [-0.9998476951563913, 0.01745240643728351, 0, -1.64046579]
  - [0, 0, 0, 1]
