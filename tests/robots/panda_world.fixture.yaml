# The same Panda wrapped in a y-up `world` root (tests/data/robots/panda_world: a bare link, one fixed joint turned
# 90 degrees and offset 0.5 m), mapped by cell_raw_depth.yaml as new-cell wrote it: the robot is referenced by the
# link it stands on, panda_link0, so the figures are the plain Panda's (measured 2026-12-23: 0.65 mm / 0.04 deg,
# 760 / 0 / 2157 voxels; 1.42 mm / 0.07 deg and 2222 false positives since the shipped graph aligns the frames). Before the base frame was data this run stopped at robot.clear_self.
graph: measure.yaml
set: {cell: panda_world}
expect:
  metrics:
    referencing.translation_mm: {min: 1.134, max: 1.701, measured: 1.417}
    referencing.rotation_deg: {min: 0.0578, max: 0.0867, measured: 0.0723}
    workspace.resolution: {near: 0.025, tol: 1.0e-9}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {min: 1725, max: 2589, measured: 2157}
