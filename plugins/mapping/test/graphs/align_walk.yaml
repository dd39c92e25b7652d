cellmap: 1
description: >
  The joint alignment on a simulated walk: the demo cell walked for 40 frames through the real long-throw ray
  table, with sim's localisation error (2 mm / 0.1 deg per frame and axis, plus drift) and a range bias field
  calibrate_range auto cannot take (bias_form smooth), fused as it is and with align joint, each map measured
  against the ground truth; and with icp too, which registers each aligned frame against the map fused before it.
params:
  data: ../../../../tests/data
  cells: ../../../../graphs/cells
  bias_form: smooth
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
    params: {min_range: 1.0, max_range: 3.3, calibrate_range: auto}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: sim.depth}
    params: {min_range: 1.0, max_range: 3.3, calibrate_range: auto, align: joint}
  - id: distance_off
    type: eval.cloud_distance
    inputs: {cloud: off.cloud, reference: sim.cloud}
    params: {max_distance: 0.1, both_directions: false}
  - id: distance
    type: eval.cloud_distance
    inputs: {cloud: fuse.cloud, reference: sim.cloud}
    params: {max_distance: 0.1, both_directions: false}
  - id: both
    type: mapping.depth_fuser
    inputs: {depth: sim.depth}
    params: {min_range: 1.0, max_range: 3.3, calibrate_range: auto, align: joint, icp: true}
  - id: distance_both
    type: eval.cloud_distance
    inputs: {cloud: both.cloud, reference: sim.cloud}
    params: {max_distance: 0.1, both_directions: false}
