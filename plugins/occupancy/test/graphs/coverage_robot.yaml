cellmap: 1
description: coverage_frames.yaml's first mistake, the robot wired and the scans left in the map frame.
inputs:
  scans: scans, map frame
  robot: the posed robot
  seed: unused here
nodes:
  - id: coverage
    type: occupancy.coverage
    inputs: {scans: graph.scans, robot: graph.robot}
