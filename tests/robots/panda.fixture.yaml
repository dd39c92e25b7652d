# The Panda (root panda_link0) mapped by cell_raw_depth.yaml as new-cell wrote it (robot_cells.sh), against the
# session's truth. Measured (2026-12-23, 30 frames, seed 8 cm / 8 deg off): 0.77 mm / 0.10 deg; the box's 760
# voxels, none missed where a path reaches them, 2046 false positives (the padded table top beside it).
graph: measure.yaml
set: {cell: panda}
expect:
  metrics:
    referencing.translation_mm: {near: 0.8, tol: 1.5}
    referencing.rotation_deg: {near: 0.1, tol: 0.15}
    workspace.resolution: {near: 0.025, tol: 1.0e-9}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {near: 2046, tol: 150}
