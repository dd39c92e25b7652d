cellmap: 1
description: Maps read in two frames are refused, not compared.
nodes:
  - id: block
    type: io.read_octomap
    params: {path: ../data/block.bt, frame: panda_link0}
  - id: shifted
    type: io.read_octomap
    params: {path: ../data/block_shifted.bt, frame: base_link}
  - id: agreement
    type: eval.map_agreement
    inputs: {map: block.map, reference: shifted.map}
