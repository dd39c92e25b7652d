cellmap: 1
description: >
  What the cell new-cell wrote made of a simulated session, against the session's truth: the registered base
  pose (the run's robot_pose.yaml, read back by robot.seed) and the workspace OctoMap (workspace.bt, whose frame
  comes from the pose file written beside it) against the simulated objects. robot_cells.sh copies this graph
  and the fixtures next to its sessions and cells.
params:
  cell: panda                 # the new cell's folder (its run in out/)
  session: session            # the simulated session (ground_truth/)
  base: panda_link0           # the robot's base frame, as its model names it
nodes:
  - id: pose
    type: robot.seed
    params: {file: "${cell}/out/robot_pose.yaml", base_frame: "${base}"}
  - id: referencing
    type: eval.referencing
    inputs: {transform: pose.transform}
    params: {truth_file: "${session}/ground_truth/robot_pose.yaml", truth_preset: y_up_to_z_up}
  - id: workspace
    type: io.read_octomap
    params: {path: "${cell}/out/workspace.bt", pose: "${cell}/out/robot_pose.yaml"}
  - id: voxels
    type: eval.voxels
    inputs: {map: workspace.map}
    params: {objects_file: "${session}/ground_truth/objects.yaml", evaluate: [box]}
