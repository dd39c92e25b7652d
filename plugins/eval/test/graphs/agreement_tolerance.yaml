cellmap: 1
description: The block against the shifted block (../data/make_blocks.yaml) at tolerance 0 and 3.
nodes:
  - id: block
    type: io.read_octomap
    params: {path: ../data/block.bt, frame: base_link}
  - id: shifted
    type: io.read_octomap
    params: {path: ../data/block_shifted.bt, frame: base_link}
  - id: same
    type: eval.map_agreement
    inputs: {map: block.map, reference: shifted.map}
    params: {tolerance: 0}
  - id: three
    type: eval.map_agreement
    inputs: {map: block.map, reference: shifted.map}
    params: {tolerance: 3}
