cellmap: 1
description: >
  An allowed-contact zone clears the bar's voxels inside it before padding; the zones are written back,
  and exported as a MoveIt scene and a controller YAML.
nodes:
  - id: read
    type: io.read_cloud
    params: {path: bar.xyz, frame: base_link}
  - id: build
    type: occupancy.build
    params: {leaf: 0.05}
    inputs: {cloud: read.cloud}
  - id: zones
    type: zones.read
    params: {path: zones.yaml}
  - id: contact
    type: occupancy.apply_zones
    inputs: {occupancy: build.occupancy, zones: zones.zones}
  - id: pad
    type: occupancy.pad
    inputs: {occupancy: contact.occupancy}
  - id: write_map
    type: io.write_octomap
    params: {path: cell.bt}
    inputs: {map: pad.occupancy}
  - id: write_zones
    type: zones.write
    params: {path: zones_out.yaml}
    inputs: {zones: zones.zones}
  - id: moveit
    type: zones.export_moveit
    params: {scene: cell.scene, controller: cell_zones.yaml}
    inputs: {zones: zones.zones}
