cellmap: 1
description: >
  A map whose voxels were all cleared (its leaves are free, none occupied) is refused, not given a share of
  nothing.
nodes:
  - id: block
    type: io.read_octomap
    params: {path: ../data/block.bt, frame: base_link}
  - id: edits
    type: occupancy.read_edits
    params: {path: agreement_clear_all.yaml}
  - id: clear
    type: occupancy.edit
    inputs: {occupancy: block.map, voxel_edits: edits.voxel_edits}
  - id: shifted
    type: io.read_octomap
    params: {path: ../data/block_shifted.bt, frame: base_link}
  - id: agreement
    type: eval.map_agreement
    inputs: {map: clear.occupancy, reference: shifted.map}
