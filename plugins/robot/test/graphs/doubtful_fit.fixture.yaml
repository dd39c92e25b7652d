# A fit no map can vouch for (a cylinder's yaw) fails with one line naming both poses, their scores and what
# to do, and writes nothing: not the pose files, not the run's other outputs. The fit's own turn says the same
# (max_fit_turn_sigma, since session 24).
graph: doubtful_fit.yaml
expect:
  exit: 1
  error: "error: node 'register' (robot.register, doubtful_fit.yaml:22:9): robot.register: doubtful fit: the best pose (1.000, 0.500, 0.750) m yaw -12.0 deg scores 0.960, a rival 0.0 cm / 7.8 deg away at (1.000, 0.500, 0.750) m yaw -3.9 deg scores 0.960 (margin 0.000 < min_margin 0.020); move the seed closer to the robot's base, add yaw_restarts or give scans; and the robot's shape pins its turn about its base's z only to 0.24 deg, 1 sigma of the fit alone, above max_fit_turn_sigma 0.20 deg: as posed, it is near-symmetric about that axis, so a few millimetres of map error turn it there unseen; give joint values that reach the arm away from that axis, or set on_doubt: warn (the cell's params) to go on with the fit flagged"
  nothing_written: true
