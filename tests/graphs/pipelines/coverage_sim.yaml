cellmap: 1
description: >
  occupancy.coverage on the demo walk (the demo cell, 90 frames, in memory) and on the same walk cut short (its
  first 22 and 45 frames), each beside the ground truth: of the true surface within the robot's reach, the share
  no map point lies within `near` of. The robot is found once, in the whole walk's map; the cut walks' scans are
  in the same map frame.
params:
  graphs: ../../../graphs
  data: ../../../tests/data
  frames: 90
  reach: 1.3
  near: 0.05
nodes:
  - id: robot
    include: ../../../graphs/cells/demo_robot.yaml
  - id: sim
    type: sim.cell
    inputs: {robot: robot.robot}
    params:
      description: "${graphs}/cells/demo_cell.yaml"
      calibration: "${data}/hololens2/longthrow-calibration/calibration/rm_depth_longthrow"
      frames: "${frames}"
      write_files: false
  - id: full
    include: coverage_walk.yaml
    params: {frames: 0, reach: "${reach}", near: "${near}"}
    inputs: {depth: sim.depth, transform: register.transform, robot: robot.robot, truth: truth_reach.cloud}
  - id: half
    include: coverage_walk.yaml
    params: {frames: 45, reach: "${reach}", near: "${near}"}
    inputs: {depth: sim.depth, transform: register.transform, robot: robot.robot, truth: truth_reach.cloud}
  - id: quarter
    include: coverage_walk.yaml
    params: {frames: 22, reach: "${reach}", near: "${near}"}
    inputs: {depth: sim.depth, transform: register.transform, robot: robot.robot, truth: truth_reach.cloud}
  - id: clean
    include: ../../../graphs/common/clean_basic.yaml
    inputs: {cloud: full.map}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${graphs}/cells/demo_seed.yaml"}
  - id: register
    type: robot.register
    inputs: {map: clean.cloud, robot: robot.cloud, seed: seed.transform}
  - id: truth_zup
    type: filter.transform
    inputs: {cloud: sim.cloud}
    params: {preset: y_up_to_z_up, frame: map}
  - id: truth_base
    type: filter.transform
    inputs: {cloud: truth_zup.cloud, transform: register.transform}
  - id: truth_reach
    type: filter.crop
    inputs: {cloud: truth_base.cloud}
    params: {shape: sphere, center: [0, 0, 0], radius: "${reach}"}
