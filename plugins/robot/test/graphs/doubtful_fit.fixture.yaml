# A fit no map can vouch for (a cylinder's yaw) fails with one line naming both poses, their scores and what
# to do, and writes nothing: not the pose files, not the run's other outputs. The fit's own turn would say the same
# (max_fit_turn_sigma, since session 24): the graph sets it out of the way, so that this is the rival's line.
graph: doubtful_fit.yaml
expect:
  exit: 1
  error: "error: node 'register' (robot.register, doubtful_fit.yaml:22:9): robot.register: doubtful fit: the best pose (1.000, 0.500, 0.750) m yaw -12.0 deg scores 0.960, a rival 0.0 cm / 7.8 deg away at (1.000, 0.500, 0.750) m yaw -3.9 deg scores 0.960 (margin 0.000 < min_margin 0.020); move the seed closer to the robot's base, add yaw_restarts or give scans"
  nothing_written: true
