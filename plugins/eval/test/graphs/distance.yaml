cellmap: 1
description: Two ground-truth samplings of one cell (seeds 1 and 2) against each other, and the true base against a hand-made pose 5 mm and 1 degree off it.
params:
  cell: ../../../../graphs/cells/demo_cell.yaml
nodes:
  - id: a
    type: sim.cell
    params: {description: "${cell}", frames: 2, seed: 1, gt_spacing: 0.02, write_files: false}
  - id: b
    type: sim.cell
    params: {description: "${cell}", frames: 2, seed: 2, gt_spacing: 0.02, write_files: false}
  - id: dist
    type: eval.cloud_distance
    inputs: {cloud: a.cloud, reference: b.cloud}
    params: {max_distance: 0.05, bins: 20, csv: histogram.csv}
  - id: ref
    type: eval.referencing
    inputs: {transform: b.transform}
    params: {truth_file: truth_offset.yaml}
