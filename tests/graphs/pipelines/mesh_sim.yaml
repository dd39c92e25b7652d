cellmap: 1
description: >
  The mesh-sampled pipeline end to end on a simulated spatial-mapping mesh (in memory),
  measured against the simulation's ground truth.
params:
  graphs: ../../../graphs
  data: ../../../tests/data
  frames: 30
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
  - id: zup
    type: filter.transform
    inputs: {mesh: sim.spatial_mesh}
    params: {preset: y_up_to_z_up, frame: map}
  - id: sample
    type: mapping.mesh_sampler
    inputs: {mesh: zup.mesh}
    params: {mode: density, density: 40000, seed: 1}
  - id: clean
    include: ../../../graphs/common/clean.yaml
    inputs: {cloud: sample.cloud}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${graphs}/cells/demo_seed.yaml"}
  - id: workspace
    include: ../../../graphs/common/workspace.yaml
    inputs: {cloud: clean.cloud, register_map: clean.cloud, robot_cloud: robot.cloud, robot: robot.robot, seed: seed.transform}
    params: {map: mesh, map_error: 0.05}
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
