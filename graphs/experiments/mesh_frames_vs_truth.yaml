cellmap: 1
description: The spatial-mesh pipeline referenced with a few depth frames, on a simulated cell, measured against the cell's ground truth.
params:
  cell: ../../cellmap-out/demo/cell
  frame_step: 3
nodes:
  - id: pipeline
    include: ../cell_mesh_frames.yaml
    params: {mesh: "${cell}/spatial_mesh.obj", recording: "${cell}/recording", frame_step: "${frame_step}"}
  - id: eval
    include: ../common/evaluate.yaml
    params: {cell: "${cell}"}
    inputs: {map: pipeline.map, transform: pipeline.transform, occupancy: pipeline.occupancy, unpadded: pipeline.unpadded, robot: pipeline.robot}
