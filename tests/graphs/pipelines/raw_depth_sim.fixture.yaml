graph: raw_depth_sim.yaml
expect:
  metrics:
    sim.frames: {equals: 30}
    referencing.translation_mm: {max: 25}
    referencing.rotation_deg: {max: 2.5}
    # The floor's range calibration (sim's bias: 5 mm on axis, 30 mm more at the edge) took the mean from 11.7 to
    # 5.1 mm and p75 from 13.0 to 6.7 mm.
    distance.mean: {max: 0.008}
    distance.p75: {max: 0.009}
    fuse.range_offset: {min: 0.004, max: 0.006}
    fuse.range_edge: {min: 0.028, max: 0.032}
    voxels.cuboid.truth: {min: 100, max: 200}
    voxels.fn_reachable: {max: 40}
    workspace/finish/edit.add_voxels: {equals: 1}
    workspace/finish/edit.fill_box_voxels: {min: 1}
    # The table top lies on a 2.5 cm voxel boundary, so whether the place spot holds occupied voxels turns on a
    # millimetre of registration height (24 voxels at dz -9.5 mm, none at -8.9 mm): the zone is applied, not counted.
    workspace/finish/contact.zones: {equals: 1}
    # The robot's own volume is free in the final map; the registration is written.
    workspace/finish/self_free.voxels_cleared: {min: 1}
    # robot_inside: occupied voxels with a point inside the robot's true shapes, by eval.voxels' ray parity (not the
    # kit's test robot.clear_self frees voxels with). The unpadded map, before clear_self: measured 5.
    voxels.robot_inside: {min: 4, max: 6}
    voxels_final.robot_inside: {equals: 0}
    workspace/register.doubtful: {equals: 0}
    workspace/finish/pad.added_1: {min: 1000}
  files: [robot_pose.yaml, robot_pose.json, workspace.bt, workspace.ot, zones.scene, zones.yaml, zones_controller.yaml, workspace_cloud.pcd]
