cellmap: 1
description: >
  Voxel edits from YAML and the same edits from JSON give the same map; the edits are exported again
  (YAML and JSON) and the edited map is padded and written as .bt and .ot.
nodes:
  - id: read
    type: io.read_cloud
    params: {path: bar.xyz, frame: base_link}
  - id: build
    type: occupancy.build
    params: {leaf: 0.05}
    inputs: {cloud: read.cloud}
  - id: edits_yaml
    type: occupancy.read_edits
    params: {path: edits.yaml}
  - id: edits_json
    type: occupancy.read_edits
    params: {path: edits.json}
  - id: edit_yaml
    type: occupancy.edit
    inputs: {occupancy: build.occupancy, voxel_edits: edits_yaml.voxel_edits}
  - id: edit_json
    type: occupancy.edit
    inputs: {occupancy: build.occupancy, voxel_edits: edits_json.voxel_edits}
  - id: export_json
    type: occupancy.write_edits
    params: {path: edits_out.json}
    inputs: {voxel_edits: edits_yaml.voxel_edits}
  - id: export_yaml
    type: occupancy.write_edits
    params: {path: edits_out.yaml}
    inputs: {voxel_edits: edits_json.voxel_edits}
  - id: pad
    type: occupancy.pad
    inputs: {occupancy: edit_yaml.occupancy}
  - id: write_bt
    type: io.write_octomap
    params: {path: edited.bt}
    inputs: {map: pad.occupancy}
  - id: write_ot
    type: io.write_octomap
    params: {path: edited_unpadded.ot}
    inputs: {map: edit_json.occupancy}
