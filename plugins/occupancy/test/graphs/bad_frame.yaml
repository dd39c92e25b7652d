cellmap: 1
description: >
  A cloud still in the map frame is refused instead of being mapped in the wrong frame, when the graph names the
  frame the map must be in (unset, the map takes the cloud's frame).
nodes:
  - id: read
    type: io.read_cloud
    params: {path: bar.xyz}
  - id: build
    type: occupancy.build
    inputs: {cloud: read.cloud}
    params: {frame: panda_link0}
  - id: write
    type: io.write_octomap
    params: {path: never.bt}
    inputs: {map: build.occupancy}
