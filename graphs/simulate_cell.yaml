cellmap: 1
description: >
  Generates a HoloLens 2 session of the demo cell: a long-throw recording in the StreamRecorder layout, a
  Device-Portal-like spatial-mapping mesh, and the ground truth (scene cloud and mesh, robot pose, objects).
params:
  cell: cells/demo_cell.yaml
  frames: 90
  seed: 1
  mesh_edge: 0.12   # the spatial mesh's longest triangle edge (0.02: 215k triangles on a 144-frame walk)
  # One real HoloLens 2's long-throw ray table (hl2ss layout): the depth frames are rendered through it.
  calibration: ../tests/data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow
nodes:
  - id: robot
    include: cells/demo_robot.yaml
  - id: sim
    type: sim.cell
    inputs: {robot: robot.robot}
    params: {description: "${cell}", frames: "${frames}", seed: "${seed}", calibration: "${calibration}", mesh_edge: "${mesh_edge}"}
