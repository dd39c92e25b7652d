cellmap: 1
description: >
  Two OctoMap files of the same frame compared voxel by voxel (eval.map_agreement): how far `map` (e.g. a live
  run's workspace.bt) equals `reference` (the batch run's of the same frames). Both are read in `frame`, the
  robot's base frame (the URDF's root link), which the files do not carry.
  cellmap run plugins/eval/graphs/map_agreement.yaml --set map=live/workspace.bt --set reference=batch/workspace.bt
params:
  map: map.bt              # the map compared
  reference: reference.bt  # the map it is compared with
  frame: base_link         # both maps' frame: the demo robot's (graphs/robots/cellbot) root link
  tolerance: 1             # finest voxels apart (on each axis) two occupied voxels still agree
nodes:
  - id: read_map
    type: io.read_octomap
    params: {path: "${map}", frame: "${frame}"}
  - id: read_reference
    type: io.read_octomap
    params: {path: "${reference}", frame: "${frame}"}
  - id: agreement
    type: eval.map_agreement
    inputs: {map: read_map.map, reference: read_reference.map}
    params: {tolerance: "${tolerance}"}
