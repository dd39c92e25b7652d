graph: mesh_sim.yaml
# The spatial mesh carries a ~5 cm smooth error (Khoshelham et al.), so the robot is found less exactly than
# from raw depth; the bounds say what this pipeline achieves today.
expect:
  metrics:
    referencing.translation_mm: {max: 120}
    referencing.rotation_deg: {max: 5}
    distance.mean: {max: 0.03}
    distance.p75: {max: 0.035}
    voxels.cuboid.truth: {min: 100, max: 200}
    sample.points: {min: 1000000}
    workspace/finish/self_free.voxels_cleared: {min: 1}
    # robot_inside: occupied voxels with a point inside the robot's true shapes, by eval.voxels' ray parity (not the
    # kit's test robot.clear_self frees voxels with). The unpadded map, before clear_self: measured 15.
    voxels.robot_inside: {min: 11, max: 19}
    voxels_final.robot_inside: {equals: 0}
  files: [robot_pose.yaml, robot_pose.json, workspace.bt, workspace.ot, zones.scene, zones.yaml]
