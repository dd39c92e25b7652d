cellmap: 1
description: >
  Free-space ray casting from YAML: the fuser's scans turned z-up with its cloud (one copy, shared), the robot
  found in the cleaned map, its own points taken out of the scans, the scans moved into the robot's base frame
  and ray-cast into an OctoMap kept to the robot's reach (1.3 m); measured against the simulated cuboid like
  the marking pipeline.
params:
  graphs: ../../../graphs
  data: ../../../tests/data
  frames: 30
  leaf: 0.05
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
    params: {min_range: 1.0, max_range: 3.3, calibrate_range: floor}
  - id: zup
    type: filter.transform
    inputs: {cloud: fuse.cloud, scans: fuse.scans}
    params: {preset: y_up_to_z_up, frame: map}
  - id: clean
    include: ../../../graphs/common/clean_basic.yaml
    inputs: {cloud: zup.cloud}
  - id: seed
    type: robot.seed
    inputs: {robot: robot.robot}
    params: {file: "${graphs}/cells/demo_seed.yaml"}
  - id: register
    type: robot.register
    inputs: {map: clean.cloud, robot: robot.cloud, seed: seed.transform}
  - id: self
    type: robot.self_filter
    inputs: {cloud: zup.cloud, scans: zup.scans, transform: register.transform, robot_cloud: robot.cloud}
    params: {distance: 0.03}
  - id: to_base
    type: filter.transform
    inputs: {scans: self.scans, transform: register.transform}
  - id: build
    type: occupancy.build
    inputs: {scans: to_base.scans}
    params: {mode: raycast, leaf: "${leaf}", max_range: 3.5, keep_radius: 1.3}
  - id: voxels
    type: eval.voxels
    inputs: {map: build.occupancy, objects: sim.objects}
    params: {evaluate: [cuboid]}
  - id: write
    type: io.write_octomap
    inputs: {map: build.occupancy}
    params: {path: raycast.bt}
