cellmap: 1
description: coverage_frames.yaml's third mistake, a grid too large to hold (a 20 m reach at 1 cm cells).
inputs:
  scans: scans, map frame
  robot: unused here (the scans' map frame is then the base)
  seed: unused here
nodes:
  - id: coverage
    type: occupancy.coverage
    inputs: {scans: graph.scans}
    params: {reach: 20, leaf: 0.01}
