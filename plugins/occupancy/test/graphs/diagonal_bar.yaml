cellmap: 1
description: >
  The issue's diagonal bar: a 12 mm bar leaning in all three axes, sampled sparsely (rings every 4 cm) as a
  spatial-mapping mesh is, voxelised at 5 cm, then padded one level (2.5 cm voxels).
nodes:
  - id: read
    type: io.read_cloud
    params: {path: bar.xyz, frame: base_link}
  - id: build
    type: occupancy.build
    params: {mode: mark, leaf: 0.05}
    inputs: {cloud: read.cloud}
  - id: pad
    type: occupancy.pad
    params: {levels: 1}
    inputs: {occupancy: build.occupancy}
  - id: write_bt
    type: io.write_octomap
    params: {path: bar_padded.bt}
    inputs: {map: pad.occupancy}
  - id: write_ot
    type: io.write_octomap
    params: {path: bar_padded.ot}
    inputs: {map: pad.occupancy}
