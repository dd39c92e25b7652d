cellmap: 1
description: >
  graphs/simulate_cell.yaml with the UR5's visual meshes in the demo cell instead of the primitive cellbot: a
  recording and a spatial mesh of a cell with a real robot's meshes, for the whole-job benchmark.
params:
  frames: 144
  seed: 1
  calibration: ../../../../tests/data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow
nodes:
  - id: robot
    include: ur5_visual_robot.yaml
  - id: sim
    type: sim.cell
    inputs: {robot: robot.robot}
    params: {description: ../../../../graphs/cells/demo_cell.yaml, frames: "${frames}", seed: "${seed}", calibration: "${calibration}"}
