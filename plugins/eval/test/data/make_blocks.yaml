cellmap: 1
description: >
  Writes block.bt and block_shifted.bt, the maps test/graphs/agreement*.fixture.yaml compare: block.xyz, one point
  at the centre of each voxel of a 6x4x3 block of 5 cm voxels from the origin, and block_shifted.xyz, the same
  block one voxel further in x and one lone voxel at x index 8, each marked into an OctoMap (pruned, so aligned
  2x2x2 blocks are coarse leaves). Run from this folder:
  cellmap run make_blocks.yaml --out . && rm run-report.json
nodes:
  - id: read_block
    type: io.read_cloud
    params: {path: block.xyz, frame: base_link}
  - id: block
    type: occupancy.build
    params: {mode: mark, leaf: 0.05}
    inputs: {cloud: read_block.cloud}
  - id: write_block
    type: io.write_octomap
    params: {path: block.bt}
    inputs: {map: block.occupancy}
  - id: read_shifted
    type: io.read_cloud
    params: {path: block_shifted.xyz, frame: base_link}
  - id: shifted
    type: occupancy.build
    params: {mode: mark, leaf: 0.05}
    inputs: {cloud: read_shifted.cloud}
  - id: write_shifted
    type: io.write_octomap
    params: {path: block_shifted.bt}
    inputs: {map: shifted.occupancy}
