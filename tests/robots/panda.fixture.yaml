# The Panda (root panda_link0) mapped by cell_raw_depth.yaml as new-cell wrote it (robot_cells.sh), against the
# session's truth. Measured (2026-12-23, 30 frames, seed 8 cm / 8 deg off): 0.65 mm / 0.04 deg (1.42 mm /
# 0.07 deg since cell_raw_depth.yaml aligns 10 of the frames: on the corpus align joint takes the wrong yaws out, on
# this one cell it is 0.8 mm worse, still right); the box's 760
# voxels, none missed where a path reaches them, 2157 false positives (the padded table top beside it). The session
# renders the Panda's visual meshes and registration samples them (0.77 mm / 0.10 deg when both were the collision
# meshes).
graph: measure.yaml
set: {cell: panda}
expect:
  metrics:
    referencing.translation_mm: {min: 1.134, max: 1.701, measured: 1.417}
    referencing.rotation_deg: {min: 0.0578, max: 0.0867, measured: 0.0723}
    workspace.resolution: {near: 0.025, tol: 1.0e-9}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {min: 1725, max: 2589, measured: 2157}
