cellmap: 1
description: >
  Measures a pipeline's result against a simulated cell's ground truth, as the paper measured the HoloLens
  against a laser scan: cloud-to-cloud distances of the map, the referencing error, and false-positive /
  false-negative voxels of the workspace map against the objects.
params:
  cell: ../../cellmap-out/demo/cell         # what graphs/simulate_cell.yaml wrote
  overlap: 0.1                              # distances beyond this are outside the overlap [m]
  objects: [cuboid]                         # the paper counted voxels of its 20x20x30 cm cuboid
inputs:
  map: the pipeline's map cloud, z-up map frame
  transform: the pipeline's referencing result (map -> robot base)
  occupancy: the pipeline's workspace map (robot base frame), padded
  unpadded: the same before padding
  robot: the posed robot (robot.model), base frame
nodes:
  - id: truth_cloud
    type: io.read_cloud
    params: {path: "${cell}/ground_truth/scene.pcd"}
  - id: truth_zup
    type: filter.transform
    inputs: {cloud: truth_cloud.cloud}
    params: {preset: y_up_to_z_up, frame: map}
  - id: distance
    type: eval.cloud_distance
    inputs: {cloud: graph.map, reference: truth_zup.cloud}
    params: {max_distance: "${overlap}", csv: distance_histogram.csv}
  - id: referencing
    type: eval.referencing
    inputs: {transform: graph.transform}
    params: {truth_file: "${cell}/ground_truth/robot_pose.yaml", invert: true, truth_preset: y_up_to_z_up}
  - id: voxels
    type: eval.voxels
    inputs: {map: graph.unpadded, robot: graph.robot}
    params: {objects_file: "${cell}/ground_truth/objects.yaml", evaluate: "${objects}", csv: voxels.csv}
  - id: voxels_padded
    type: eval.voxels
    inputs: {map: graph.occupancy, robot: graph.robot}
    params: {objects_file: "${cell}/ground_truth/objects.yaml", evaluate: "${objects}", csv: voxels_padded.csv}
