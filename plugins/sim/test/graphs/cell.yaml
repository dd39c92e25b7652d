cellmap: 1
description: A synthetic cell rendered along a short walk; recording, spatial mesh and ground truth written.
params:
  data: ../../../../tests/data
  frames: 12
nodes:
  - id: sim
    type: sim.cell
    params:
      description: ../../../../graphs/cells/demo_cell.yaml
      calibration: "${data}/hololens2/longthrow-calibration/calibration/rm_depth_longthrow"
      frames: ${frames}
      layout: both
