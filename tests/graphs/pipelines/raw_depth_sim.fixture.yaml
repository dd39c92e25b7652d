graph: raw_depth_sim.yaml
expect:
  metrics:
    sim.frames: {equals: 30}
    referencing.translation_mm: {max: 25}
    referencing.rotation_deg: {max: 2.5}
    # The floor's range calibration (calibrate_range auto; sim's bias: 5 mm on axis, 30 mm more at the edge) took
    # the mean from 11.7 to 5.16 mm and p75 from 13.0 to 6.74 mm. The field, a quadratic over the image: 6.32 ± 1.05 mm
    # at the image centre (true 5.20), 7.46 ± 0.97 halfway to the bottom (6.55), 10.98 ± 1.19 halfway to the top
    # (9.51); the bounds are the truth ± 2 sigma.
    distance.mean: {max: 0.006}
    distance.p75: {max: 0.0075}
    fuse.range_calibration: {equals: applied}
    fuse.range_bias_centre: {min: 0.0031, max: 0.0073}
    fuse.range_bias_bottom: {min: 0.0046, max: 0.0085}
    fuse.range_bias_top: {min: 0.0071, max: 0.0119}
    voxels.cuboid.truth: {min: 100, max: 200}
    voxels.fn_reachable: {max: 40}
    workspace/finish/edit.add_voxels: {equals: 1}
    workspace/finish/edit.fill_box_voxels: {min: 1}
    # The table top lies on a 2.5 cm voxel boundary, so whether the place spot holds occupied voxels turns on a
    # millimetre of registration height (24 voxels at dz -9.5 mm, none at -8.9 mm): the zone is applied, not counted.
    workspace/finish/contact.zones: {equals: 1}
    # The robot's own volume is free in the final map; the registration is written.
    workspace/finish/self_free.voxels_cleared: {min: 1}
    voxels_final.robot_inside: {equals: 0}
    workspace/register.doubtful: {equals: 0}
    workspace/finish/pad.added_1: {min: 1000}
  files: [robot_pose.yaml, robot_pose.json, workspace.bt, workspace.ot, zones.scene, zones.yaml, zones_controller.yaml, workspace_cloud.pcd]
