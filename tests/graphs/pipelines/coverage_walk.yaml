cellmap: 1
description: >
  One walk of coverage_sim.yaml: its first `frames` frames fused, turned z-up, measured by occupancy.coverage
  (graphs/common/coverage.yaml), and the true reachable surface's share near the map (truth_seen's
  reference_overlap_fraction).
params:
  frames: 0
  reach: 1.3
  near: 0.05
inputs:
  depth: the whole walk's frames (sim.cell)
  transform: map -> robot base
  robot: the posed robot, base frame
  truth: the true surface within reach, base frame
outputs:
  map: zup.cloud
nodes:
  - id: take
    type: mapping.take_frames
    inputs: {depth: graph.depth}
    params: {count: "${frames}"}
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: take.depth}
    params: {min_range: 1.0, max_range: 3.3}
  - id: zup
    type: filter.transform
    inputs: {cloud: fuse.cloud, scans: fuse.scans}
    params: {preset: y_up_to_z_up, frame: map}
  - id: coverage
    include: ../../../graphs/common/coverage.yaml
    params: {reach: "${reach}"}
    inputs: {scans: zup.scans, transform: graph.transform, robot: graph.robot}
  - id: map_base
    type: filter.transform
    inputs: {cloud: zup.cloud, transform: graph.transform}
  - id: map_reach
    type: filter.crop
    inputs: {cloud: map_base.cloud}
    params: {shape: sphere, center: [0, 0, 0], radius: 1.5}
  - id: map_voxels
    type: filter.voxel_grid
    inputs: {cloud: map_reach.cloud}
    params: {leaf: 0.01}
  - id: truth_seen
    type: eval.cloud_distance
    inputs: {cloud: map_voxels.cloud, reference: graph.truth}
    params: {max_distance: "${near}"}
