# The Panda's spatial mesh with its recording: new-cell picks cell_mesh_frames.yaml (the mesh is the workspace,
# the robot is referenced in every 3rd depth frame). Measured 2026-12-24: 2.13 mm / 0.10 deg with the graph's
# `align: joint` on 10 of the frames (1.97 mm / 0.08 deg without: the mesh's own 5 cm field does not move it); the
# box's 760 voxels, none missed where reachable, 1932 false positives.
graph: measure.yaml
set: {cell: panda_mesh_frames}
expect:
  metrics:
    referencing.translation_mm: {min: 1.574, max: 2.361, measured: 1.968}
    referencing.rotation_deg: {min: 0.08130, max: 0.1220, measured: 0.1016}
    workspace.resolution: {near: 0.025, tol: 1.0e-9}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {min: 1562, max: 2342, measured: 1952}
