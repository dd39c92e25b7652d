cellmap: 1
description: >
  The range calibration on sim.cell's bias forms: the demo cell walked for 40 frames through the real long-throw
  ray table, fused without the calibration and with calibrate_range auto (or floor), each map measured against
  the ground truth.
params:
  data: ../../../../tests/data
  cells: ../../../../graphs/cells
  bias_form: radial
  calibrate_range: auto
  range_scale: 0             # the fuser's range_scale (with bias_form scale: the scale given, as measured once)
  frames: 40
  seed: 1
nodes:
  - id: sim
    type: sim.cell
    params:
      description: "${cells}/demo_cell.yaml"
      calibration: "${data}/hololens2/longthrow-calibration/calibration/rm_depth_longthrow"
      frames: "${frames}"
      seed: "${seed}"
      bias_form: "${bias_form}"
      write_files: false
  - id: off
    type: mapping.depth_fuser
    inputs: {depth: sim.depth}
    params: {min_range: 1.0, max_range: 3.3}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: sim.depth}
    params: {min_range: 1.0, max_range: 3.3, calibrate_range: "${calibrate_range}", range_scale: "${range_scale}"}
  - id: distance_off
    type: eval.cloud_distance
    inputs: {cloud: off.cloud, reference: sim.cloud}
    params: {max_distance: 0.1, both_directions: false}
  - id: distance
    type: eval.cloud_distance
    inputs: {cloud: fuse.cloud, reference: sim.cloud}
    params: {max_distance: 0.1, both_directions: false}
