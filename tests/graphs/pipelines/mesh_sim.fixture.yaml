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
    voxels_final.robot_inside: {equals: 0}
  files: [robot_pose.yaml, robot_pose.json, workspace.bt, workspace.ot, zones.scene, zones.yaml]
