cellmap: 1
description: >
  A HoloLens 2 session of the Panda's cell (panda_cell.yaml) through the real long-throw ray table: the
  StreamRecorder recording, the spatial mesh and the ground truth that robot_cells.sh maps with new-cell's cell.
  The robot is posed as robot_cells.sh tells new-cell (--joint).
params:
  cell: panda_cell.yaml
  frames: 30
  urdf: ../data/robots/example-robot-data/robots/panda_description/urdf/panda.urdf
  calibration: ../data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow
nodes:
  - id: robot
    type: robot.model
    params:
      urdf: "${urdf}"
      packages: {example-robot-data: ../data/robots/example-robot-data}
      geometry: visual   # the surface a headset sees (the Panda's collision meshes are coarser shells)
      joints: {panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, panda_joint7: 0.785}
  - id: sim
    type: sim.cell
    inputs: {robot: robot.robot}
    params: {description: "${cell}", frames: "${frames}", calibration: "${calibration}"}
