# The Panda's spatial mesh with its recording: new-cell picks cell_mesh_frames.yaml (the mesh is the workspace,
# the robot is referenced in every 3rd depth frame). Measured 2026-12-23: 1.90 mm / 0.11 deg (the mesh's own 5 cm
# field does not move it); the box's 760 voxels, none missed where reachable, 1932 false positives.
graph: measure.yaml
set: {cell: panda_mesh_frames}
expect:
  metrics:
    referencing.translation_mm: {near: 1.9, tol: 2.0}
    referencing.rotation_deg: {near: 0.11, tol: 0.15}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {near: 1932, tol: 150}
