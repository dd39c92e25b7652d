cellmap: 1
description: >
  The raw-depth pipeline end to end on a small simulated session (in memory, the real long-throw ray table),
  measured against the simulation's ground truth.
params:
  graphs: ../../../graphs
  data: ../../../tests/data
  frames: 30
  icp: false
  calibrate_range: floor
  clean: ../../../graphs/common/clean.yaml
nodes:
  - id: robot
    include: ../../../graphs/cells/demo_robot.yaml
  - id: sim
    type: sim.cell
    inputs: {robot: robot.robot}
    params:
      description: "${graphs}/cells/demo_cell.yaml"
      calibration: "${data}/hololens2/longthrow-calibration/calibration/rm_depth_longthrow"
      frames: "${frames}"
      write_files: false
  - id: fuse
    type: mapping.depth_fuser
    inputs: {depth: sim.depth}
    params: {min_range: 1.0, max_range: 3.3, icp: "${icp}", calibrate_range: "${calibrate_range}"}
  - id: zup
    type: filter.transform
    inputs: {cloud: fuse.cloud}
    params: {preset: y_up_to_z_up, frame: map}
  - id: clean
    include: "${clean}"
    inputs: {cloud: zup.cloud}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${graphs}/cells/demo_seed.yaml"}
  - id: workspace
    include: ../../../graphs/common/workspace.yaml
    inputs: {cloud: clean.cloud, register_map: clean.cloud, robot_cloud: robot.cloud, robot: robot.robot, seed: seed.transform}
  - id: truth_zup
    type: filter.transform
    inputs: {cloud: sim.cloud}
    params: {preset: y_up_to_z_up, frame: map}
  - id: distance
    type: eval.cloud_distance
    inputs: {cloud: clean.cloud, reference: truth_zup.cloud}
    params: {max_distance: 0.1}
  - id: referencing
    type: eval.referencing
    inputs: {transform: workspace.transform, truth: sim.transform}
    params: {invert: true, truth_preset: y_up_to_z_up}
  - id: voxels
    type: eval.voxels
    inputs: {map: workspace.unpadded, objects: sim.objects, robot: robot.robot}
    params: {evaluate: [cuboid]}
  - id: voxels_final
    type: eval.voxels
    inputs: {map: workspace.occupancy, objects: sim.objects, robot: robot.robot}
    params: {evaluate: [cuboid]}
