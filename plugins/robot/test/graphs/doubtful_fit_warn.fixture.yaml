# on_doubt: warn goes on, flags the run report (register.doubtful = 1) and writes the pose files; the height,
# tilt and position the support fixed are right even though the yaw is not known.
graph: doubtful_fit.yaml
set:
  on_doubt: warn
expect:
  exit: 0
  metrics:
    register.doubtful: {equals: 1}
    register.support: {equals: 1}
    register.margin: {min: 0.00016, max: 0.00025, measured: 0.0002}
    pose.x: {near: 1.0, tol: 0.002}
    pose.y: {near: 0.5, tol: 0.002}
    pose.z: {near: 0.75, tol: 0.002}
  files:
    - post_pose.yaml
    - post_pose.json
