cellmap: 1
description: The mesh-sampled pipeline on a simulated cell, measured against the cell's ground truth.
params:
  cell: ../../cellmap-out/demo/cell
nodes:
  - id: pipeline
    include: ../cell_mesh.yaml
    params: {mesh: "${cell}/spatial_mesh.obj"}
  - id: eval
    include: ../common/evaluate.yaml
    params: {cell: "${cell}"}
    inputs: {map: pipeline.map, transform: pipeline.transform, occupancy: pipeline.occupancy, unpadded: pipeline.unpadded, robot: pipeline.robot}
