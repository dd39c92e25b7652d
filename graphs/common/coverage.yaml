cellmap: 1
description: >
  Coverage without ground truth (occupancy.coverage): the fuser's scans ray-cast into a grid about the robot's
  base, the reachable surface still unseen (unknown cells within reach bordering the free space the walk looked
  through) against the seen, and where to stand to see the largest unseen patches. The editor shows the share,
  the unseen cells and the standpoints. Cost on the demo's raw-depth job: docs/editor.md ("Coverage").
params:
  reach: 1.3            # D_reach: radius of the robot's reach about its base [m]
  leaf: 0.1             # the coverage grid's cell [m]
  ray_step: 1           # cast every n-th point of a scan
  head_height: 1.6      # a person's eye above the floor: standpoints stand this far below the walk's own eye height [m]
inputs:
  scans: the fuser's scans with their sensor origins, z up, map frame (or in the base frame, with transform unwired)
  transform: map -> robot base (the workspace's registration)
  occupancy: "the workspace before padding, base frame: its occupied voxels (the user's edits too) are seen"
  robot: "the posed robot (robot.model), base frame: its own cells are neither seen nor unseen"
outputs:
  unseen: coverage.unseen
  standpoints: coverage.standpoints
nodes:
  - id: coverage
    type: occupancy.coverage
    inputs: {scans: graph.scans, transform: graph.transform, occupancy: graph.occupancy, robot: graph.robot}
    params: {reach: "${reach}", leaf: "${leaf}", ray_step: "${ray_step}", head_height: "${head_height}"}
