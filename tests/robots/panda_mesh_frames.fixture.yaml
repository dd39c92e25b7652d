# The Panda's spatial mesh with its recording: new-cell picks cell_mesh_frames.yaml (the mesh is the workspace,
# the robot is referenced in every 3rd depth frame). Measured 2026-12-24: 2.13 mm / 0.10 deg with the graph's
# `align: joint` on 10 of the frames (1.97 mm / 0.08 deg without: the mesh's own 5 cm field does not move it); the
# box's 760 voxels, none missed where reachable, 1932 false positives. Since 2026-12-25 the floor's fit reads all
# 30 frames, not the 10 fused (28 with floor, applied either way): 2.62 mm / 0.06 deg, 1976 false positives.
graph: measure.yaml
set: {cell: panda_mesh_frames}
expect:
  metrics:
    referencing.translation_mm: {min: 2.094, max: 3.141, measured: 2.618}
    referencing.rotation_deg: {min: 0.0510, max: 0.0766, measured: 0.0638}
    workspace.resolution: {near: 0.025, tol: 1.0e-9}
    voxels.box.truth: {equals: 760}
    voxels.box.fn_reachable: {equals: 0}
    voxels.box.fp: {min: 1581, max: 2371, measured: 1976}
