cellmap: 1
description: >
  occupancy.coverage given scans in another frame than the robot's or the transform's: two frames of the demo
  cell (in memory) fused and turned z-up, so in the map frame. `wire` picks the mistake: robot (the robot wired,
  no transform), seed (the seed, base -> map, wired as if it were map -> base) or huge (a grid too large).
params:
  graphs: ../../../../graphs
  data: ../../../../tests/data
  wire: robot
nodes:
  - id: robot
    include: ../../../../graphs/cells/demo_robot.yaml
  - id: sim
    type: sim.cell
    inputs: {robot: robot.robot}
    params:
      description: "${graphs}/cells/demo_cell.yaml"
      calibration: "${data}/hololens2/longthrow-calibration/calibration/rm_depth_longthrow"
      frames: 2
      write_files: false
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: sim.depth}
    params: {min_range: 1.0, max_range: 3.3, calibrate_range: "off"}
  - id: zup
    type: filter.transform
    inputs: {cloud: fuse.cloud, scans: fuse.scans}
    params: {preset: y_up_to_z_up, frame: map}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${graphs}/cells/demo_seed.yaml"}
  - id: coverage
    include: coverage_${wire}.yaml
    inputs: {scans: zup.scans, robot: robot.robot, seed: seed.transform}
