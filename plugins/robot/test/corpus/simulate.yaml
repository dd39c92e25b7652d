cellmap: 1
description: >
  A HoloLens 2 session of one corpus robot in one placement (cells/): a long-throw recording through the real ray
  table, a spatial mesh with a smooth error field, and the ground truth. simulate.sh sets every parameter.
params:
  robot: robot.yaml          # sub-graph with output `robot`: the corpus robot, posed (simulate.sh writes it)
  cell: cells/floor.yaml
  frames: 12
  seed: 1
  mesh_error: 0.02           # RMS vertex displacement of the spatial mesh's error field (m)
  bias_form: radial          # the long-throw range bias's form (sim.cell: radial, table1, smooth, rows, scale, wiggle, none)
  bias_amplitude: 0.014      # the smooth, rows and wiggle forms' largest bias, the scale form's at 2 m (m)
  bias_period: 1.2           # the wiggle form's period in range (m)
  walk_radius: 1.8
  walk_center: [0, 0]
  arc: 300
  start_angle: 180
  look_height: 0.5
  head_height: 1.6
  head_sweep: 25             # the head's left/right scan (deg)
  range_std: 0.0025          # the sensor and the device's tracking, sim.cell's defaults (m, deg)
  dropout: 0.002
  edge_flying: 0.15
  pose_jitter: 0.002
  pose_jitter_rotation: 0.1
  pose_drift: 0.0005
  gt_spacing: 0.03           # the ground-truth cloud: nothing here reads it densely
  calibration: ../../../../tests/data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow
nodes:
  - id: robot
    include: "${robot}"
  - id: sim
    type: sim.cell
    inputs: {robot: robot.robot}
    params: {description: "${cell}", frames: "${frames}", seed: "${seed}", calibration: "${calibration}",
             mesh_error: "${mesh_error}", bias_form: "${bias_form}", bias_amplitude: "${bias_amplitude}", bias_period: "${bias_period}",
             walk_radius: "${walk_radius}", walk_center: "${walk_center}", arc: "${arc}",
             start_angle: "${start_angle}", look_height: "${look_height}", head_height: "${head_height}",
             head_sweep: "${head_sweep}", range_std: "${range_std}", dropout: "${dropout}",
             edge_flying: "${edge_flying}", pose_jitter: "${pose_jitter}",
             pose_jitter_rotation: "${pose_jitter_rotation}", pose_drift: "${pose_drift}", gt_spacing: "${gt_spacing}"}
