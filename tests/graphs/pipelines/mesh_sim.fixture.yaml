graph: mesh_sim.yaml
# The spatial mesh carries a ~5 cm smooth error (Khoshelham et al.), so the robot is found less exactly than
# from raw depth. Every figure is deterministic (the same with --jobs 1 and 2); bounds are 25% about it.
expect:
  metrics:
    referencing.translation_mm: {min: 43, max: 71, measured: 57.0}
    referencing.rotation_deg: {min: 3.52, max: 5.5, measured: 4.40}
    distance.mean: {min: 0.0157, max: 0.0245, measured: 0.01962}
    distance.p75: {min: 0.02082, max: 0.0325, measured: 0.02603}
    voxels.cuboid.truth: {equals: 144}
    sample.points: {min: 1000000, max: 1600000, measured: 1297296}
    workspace/finish/self_free.voxels_cleared: {min: 510, max: 845, measured: 676}
    # What touched the arm and nothing else, freed after it (robot.clear_self `attached`): none of it is left round
    # the arm in the written map (eval.voxels robot_near). With `attached: keep` the same 220 stay round the
    # arm (robot_near) and the FN over every demo object is the same (8116), the FP far from them 220 more.
    workspace/finish/self_free.attached_voxels: {min: 165, max: 275, measured: 220}
    workspace/finish/self_free.attached_parts: {equals: 3}
    voxels_final.robot_near: {equals: 0}
    # robot_inside: occupied voxels with a point inside the robot's true shapes, by eval.voxels' ray parity (not the
    # kit's test robot.clear_self frees voxels with). The unpadded map, before clear_self: measured 15.
    voxels.robot_inside: {min: 12, max: 18, measured: 15}
    voxels_final.robot_inside: {equals: 0}
    voxels.fp: {min: 112, max: 186, measured: 149}
    voxels.fn_reachable: {min: 29, max: 47, measured: 38}
    voxels_final.fn_reachable: {min: 25, max: 41, measured: 33}
  files: [robot_pose.yaml, robot_pose.json, workspace.bt, workspace.ot, zones.scene, zones.yaml]
