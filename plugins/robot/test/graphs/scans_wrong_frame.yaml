cellmap: 1
description: >
  doubtful_fit.yaml's post on a table, registered with the rays of a recording that was never turned into the map's
  frame (mapping.depth_fuser's scans are in the recording's y-up world until filter.transform moves them): refused
  with both frames, before any ray is cast.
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
  - id: read
    type: mapping.read_stream_recorder
    params: {folder: ../../../mapping/test/graphs/recordings/good_frames, width: 8, height: 6}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: read.depth}
  - id: register
    type: robot.register
    inputs: {map: map.cloud, robot: post.cloud, seed: seed.transform, scans: fuse.scans}
  - id: pose
    type: robot.write_pose
    inputs: {transform: register.transform, quality: register.quality}
    params: {path: post_pose.yaml, json: post_pose.json}
