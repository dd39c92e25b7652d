cellmap: 1
description: coverage_frames.yaml's second mistake, the seed (base -> map) wired as the map -> base transform.
inputs:
  scans: scans, map frame
  robot: the posed robot
  seed: the seed, base -> map
nodes:
  - id: coverage
    type: occupancy.coverage
    inputs: {scans: graph.scans, transform: graph.seed, robot: graph.robot}
