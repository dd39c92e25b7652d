cellmap: 1
description: A padded map (2.5 cm finest voxels) against an unpadded one (5 cm) is refused, not compared.
nodes:
  - id: block
    type: io.read_octomap
    params: {path: ../data/block.bt, frame: base_link}
  - id: pad
    type: occupancy.pad
    params: {levels: 1}
    inputs: {occupancy: block.map}
  - id: shifted
    type: io.read_octomap
    params: {path: ../data/block_shifted.bt, frame: base_link}
  - id: agreement
    type: eval.map_agreement
    inputs: {map: pad.occupancy, reference: shifted.map}
