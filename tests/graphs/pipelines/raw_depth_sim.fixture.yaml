graph: raw_depth_sim.yaml
expect:
  metrics:
    sim.frames: {equals: 30}
    referencing.translation_mm: {min: 1.04, max: 1.62, measured: 1.30}
    referencing.rotation_deg: {min: 0.0928, max: 0.145, measured: 0.116}
    # The floor's range calibration (sim's bias: 5 mm on axis, 30 mm more at the edge) took the mean from 11.7 to
    # 5.1 mm and p75 from 13.0 to 6.7 mm.
    distance.mean: {min: 0.0039, max: 0.0064, measured: 0.00513}
    distance.p75: {min: 0.0051, max: 0.0084, measured: 0.00673}
    fuse.range_offset: {min: 0.00376, max: 0.006005, measured: 0.005004}
    fuse.range_edge: {min: 0.0227, max: 0.0377, measured: 0.03019}
    voxels.cuboid.truth: {equals: 144}
    voxels.fn_reachable: {equals: 0}
    voxels.fp: {min: 45, max: 73, measured: 59}
    voxels_final.fp: {min: 1670, max: 2760, measured: 2215}
    workspace/finish/edit.add_voxels: {equals: 1}
    workspace/finish/edit.fill_box_voxels: {equals: 80}
    # The table top lies on a 2.5 cm voxel boundary, so whether the place spot holds occupied voxels turns on a
    # millimetre of registration height (24 voxels at dz -9.5 mm, none at -8.9 mm): the zone is applied, not counted.
    workspace/finish/contact.zones: {equals: 1}
    # The robot's own volume is free in the final map; the registration is written.
    workspace/finish/self_free.voxels_cleared: {min: 408, max: 680, measured: 544}
    # robot_inside: occupied voxels with a point inside the robot's true shapes, by eval.voxels' ray parity (not the
    # kit's test robot.clear_self frees voxels with). The unpadded map, before clear_self: measured 5.
    voxels.robot_inside: {min: 4, max: 6, measured: 5}
    voxels_final.robot_inside: {equals: 0}
    workspace/register.doubtful: {equals: 0}
    workspace/finish/pad.added_1: {min: 2.212e+04, max: 34500, measured: 27648}
  files: [robot_pose.yaml, robot_pose.json, workspace.bt, workspace.ot, zones.scene, zones.yaml, zones_controller.yaml, workspace_cloud.pcd]
