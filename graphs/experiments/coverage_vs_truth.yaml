cellmap: 1
description: >
  The raw-depth pipeline's coverage (cell_raw_depth_coverage.yaml: pipeline/coverage/coverage) on a simulated
  walk, beside what the ground truth says:
  of the true surface within the robot's reach (sim.cell's scene cloud, in the base frame the pipeline found),
  the share with no map point within `near`. `--set frames=N` maps the walk's first N frames (a walk cut short).
params:
  cell: ../../cellmap-out/demo/cell
  frames: 0
  reach: 1.3
  near: 0.05            # a true surface point with a map point this close is seen [m]
nodes:
  - id: pipeline
    include: ../cell_raw_depth_coverage.yaml
    params: {recording: "${cell}/recording", frames: "${frames}"}
  - id: truth_cloud
    type: io.read_cloud
    params: {path: "${cell}/ground_truth/scene.pcd"}
  - id: truth_zup
    type: filter.transform
    inputs: {cloud: truth_cloud.cloud}
    params: {preset: y_up_to_z_up, frame: map}
  - id: truth_base
    type: filter.transform
    inputs: {cloud: truth_zup.cloud, transform: pipeline.transform}
  - id: truth_reach
    type: filter.crop
    inputs: {cloud: truth_base.cloud}
    params: {shape: sphere, center: [0, 0, 0], radius: "${reach}"}
  - id: map_base
    type: filter.transform
    inputs: {cloud: pipeline.map, transform: pipeline.transform}
  # reference_overlap_fraction: the share of the true reachable surface the map has seen
  - id: truth_seen
    type: eval.cloud_distance
    inputs: {cloud: map_base.cloud, reference: truth_reach.cloud}
    params: {max_distance: "${near}"}
