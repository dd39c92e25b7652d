cellmap: 1
description: >
  A robot whose yaw no map can tell (a plain cylinder on a table): robot.register finds poses turned about the
  axis that fit as well as the best, so it must refuse with one line, not return one of them.
params:
  on_doubt: fail
nodes:
  - id: scene
    type: robot.model
    params: {urdf: data/post_on_table.urdf, density: 20000}
  - id: map
    type: filter.transform
    inputs: {cloud: scene.cloud}
    params: {translation: [1.0, 0.5, 0.75], frame: map}
  - id: post
    type: robot.model
    params: {urdf: data/post.urdf, density: 20000}
  - id: seed
    type: robot.seed
    inputs: {robot: post.robot}
    params: {xyz: [1.05, 0.47, 0.755], rpy: [0, 0, 0.2]}
  - id: register
    type: robot.register
    inputs: {map: map.cloud, robot: post.cloud, seed: seed.transform}
    params: {on_doubt: "${on_doubt}", max_fit_turn_sigma: 90}   # the rival's doubt alone (its turn's: register_test)
  - id: pose
    type: robot.write_pose
    inputs: {transform: register.transform, quality: register.quality}
    params: {path: post_pose.yaml, json: post_pose.json}
