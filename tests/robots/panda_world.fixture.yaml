# The same Panda wrapped in a y-up `world` root (tests/data/robots/panda_world: a bare link, one fixed joint turned
# 90 degrees and offset 0.5 m), mapped by cell_raw_depth.yaml as new-cell wrote it: the robot is referenced by the
# link it stands on, panda_link0, so the figures are the plain Panda's (measured 2026-12-23: 0.77 mm / 0.10 deg,
# 760 / 0 / 2046 voxels). Before the base frame was data this run stopped at robot.clear_self.
graph: measure.yaml
set: {cell: panda_world}
expect:
  metrics:
    referencing.translation_mm: {near: 0.8, tol: 1.5}
    referencing.rotation_deg: {near: 0.1, tol: 0.15}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {near: 2046, tol: 150}
