# The same Panda wrapped in a y-up `world` root (tests/data/robots/panda_world: a bare link, one fixed joint turned
# 90 degrees and offset 0.5 m), mapped by cell_raw_depth.yaml as new-cell wrote it: the robot is referenced by the
# link it stands on, panda_link0, so the figures are the plain Panda's (measured 2026-12-23: 0.77 mm / 0.10 deg,
# 760 / 0 / 2046 voxels). Before the base frame was data this run stopped at robot.clear_self.
graph: measure.yaml
set: {cell: panda_world}
expect:
  metrics:
    referencing.translation_mm: {min: 0.614, max: 0.955, measured: 0.765}
    referencing.rotation_deg: {min: 0.077, max: 0.12, measured: 0.096}
    workspace.resolution: {near: 0.025, tol: 1.0e-9}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {min: 1637, max: 2557, measured: 2046}
