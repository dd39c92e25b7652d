cellmap: 1
description: The raw-depth pipeline on a simulated cell, measured against the cell's ground truth.
params:
  cell: ../../cellmap-out/demo/cell
  icp: false
  clean: ../common/clean.yaml
nodes:
  - id: pipeline
    include: ../cell_raw_depth.yaml
    params: {recording: "${cell}/recording", icp: "${icp}", clean: "${clean}"}
  - id: eval
    include: ../common/evaluate.yaml
    params: {cell: "${cell}"}
    inputs: {map: pipeline.map, transform: pipeline.transform, occupancy: pipeline.occupancy, unpadded: pipeline.unpadded, robot: pipeline.robot}
