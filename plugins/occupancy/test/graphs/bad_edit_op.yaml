cellmap: 1
description: An edit file with an unknown op fails at its line and column, and nothing is written.
nodes:
  - id: read
    type: io.read_cloud
    params: {path: bar.xyz, frame: base_link}
  - id: build
    type: occupancy.build
    inputs: {cloud: read.cloud}
  - id: edits
    type: occupancy.read_edits
    params: {path: bad_edits.yaml}
  - id: edit
    type: occupancy.edit
    inputs: {occupancy: build.occupancy, voxel_edits: edits.voxel_edits}
  - id: write
    type: io.write_octomap
    params: {path: never.bt}
    inputs: {map: edit.occupancy}
