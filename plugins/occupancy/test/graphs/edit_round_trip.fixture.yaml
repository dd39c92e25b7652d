graph: edit_round_trip.yaml
expect:
  metrics:
    edits_yaml.edits: {equals: 5}
    edits_json.edits: {equals: 5}
    edit_yaml.fill_box_voxels: {equals: 50}
    edit_yaml.clear_box_voxels: {equals: 30}
    edit_yaml.occupied: {equals: 52}   # 32 + add 1 + fill 50 - clear 30 - remove 1 (move keeps the count)
    edit_json.occupied: {equals: 52}
    edit_yaml.free: {equals: 32}
    edit_json.free: {equals: 32}
    edit_json.leaves: {equals: 56}
    edit_yaml.leaves: {equals: 56}
    export_json.edits: {equals: 5}
    pad.resolution: {near: 0.025, tol: 1.0e-12}
  files: [edited.bt, edited_unpadded.ot, edits_out.json, edits_out.yaml]
