graph: raw_depth_sim.yaml
expect:
  metrics:
    sim.frames: {equals: 30}
    referencing.translation_mm: {min: 1.2, max: 1.79, measured: 1.49}
    referencing.rotation_deg: {min: 0.0928, max: 0.145, measured: 0.116}
    # The floor's range calibration (calibrate_range auto; sim's bias: 5 mm on axis, 30 mm more at the edge) took
    # the mean from 11.7 to 5.16 mm and p75 from 13.0 to 6.74 mm. The field, a quadratic over the image: 6.32 ± 1.05 mm
    # at the image centre (true 5.20), 7.46 ± 0.97 halfway to the bottom (6.55), 10.98 ± 1.19 halfway to the top
    # (9.51): within 1.2 sigma of the truth; the bounds are 2 sigma.
    distance.mean: {min: 0.0039, max: 0.0064, measured: 0.00516}
    distance.p75: {min: 0.0051, max: 0.0084, measured: 0.00674}
    fuse.range_calibration: {equals: applied}
    fuse.range_bias_centre: {min: 0.0043, max: 0.0083, measured: 0.00632, spread: 0.00105}
    fuse.range_bias_bottom: {min: 0.0056, max: 0.0093, measured: 0.00746, spread: 0.00097}
    fuse.range_bias_top: {min: 0.0087, max: 0.0133, measured: 0.01098, spread: 0.00119}
    voxels.cuboid.truth: {equals: 144}
    voxels.fn_reachable: {equals: 0}
    voxels.fp: {min: 47, max: 77, measured: 62}
    voxels_final.fp: {min: 1670, max: 2760, measured: 2213}
    workspace/finish/edit.add_voxels: {equals: 1}
    workspace/finish/edit.fill_box_voxels: {equals: 80}
    # The table top lies on a 2.5 cm voxel boundary, so whether the place spot holds occupied voxels turns on a
    # millimetre of registration height (24 voxels at dz -9.5 mm, none at -8.9 mm): the zone is applied, not counted.
    workspace/finish/contact.zones: {equals: 1}
    # The robot's own volume is free in the final map; the registration is written.
    workspace/finish/self_free.voxels_cleared: {min: 395, max: 593, measured: 494}
    # What touched the arm and nothing else, freed after it (robot.clear_self `attached`): none of it is left round
    # the arm in the written map (eval.voxels robot_near).
    workspace/finish/self_free.attached_voxels: {min: 186, max: 310, measured: 248}
    workspace/finish/self_free.attached_parts: {equals: 3}
    voxels_final.robot_near: {equals: 0}
    # robot_inside: occupied voxels with a point inside the robot's true shapes, by eval.voxels' ray parity (not the
    # kit's test robot.clear_self frees voxels with). The unpadded map, before clear_self: measured 1 (6 before
    # occupancy.build's base_snap: the floor under the robot's foot also filled the layer above z = 0).
    voxels.robot_inside: {equals: 1}
    voxels_final.robot_inside: {equals: 0}
    workspace/register.doubtful: {equals: 0}
    workspace/finish/pad.added_1: {min: 20640, max: 34400, measured: 27520}
  files: [robot_pose.yaml, robot_pose.json, workspace.bt, workspace.ot, zones.scene, zones.yaml, zones_controller.yaml, workspace_cloud.pcd]
