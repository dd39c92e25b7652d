# The Panda (root panda_link0) mapped by cell_raw_depth.yaml as new-cell wrote it (robot_cells.sh), against the
# session's truth. Measured (2026-12-23, 30 frames, seed 8 cm / 8 deg off): 0.65 mm / 0.04 deg; the box's 760
# voxels, none missed where a path reaches them, 2157 false positives (the padded table top beside it). The session
# renders the Panda's visual meshes and registration samples them (0.77 mm / 0.10 deg when both were the collision
# meshes).
graph: measure.yaml
set: {cell: panda}
expect:
  metrics:
    referencing.translation_mm: {min: 0.5187, max: 0.7781, measured: 0.6484}
    referencing.rotation_deg: {min: 0.03247, max: 0.0487, measured: 0.04058}
    workspace.resolution: {near: 0.025, tol: 1.0e-9}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {min: 1725, max: 2589, measured: 2157}
