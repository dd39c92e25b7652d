cellmap: 1
description: A cloud still in the map frame is refused instead of being mapped in the wrong frame.
nodes:
  - id: read
    type: io.read_cloud
    params: {path: bar.xyz}
  - id: build
    type: occupancy.build
    inputs: {cloud: read.cloud}
  - id: write
    type: io.write_octomap
    params: {path: never.bt}
    inputs: {map: build.occupancy}
