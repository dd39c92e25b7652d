graph: cell.yaml
expect:
  metrics:
    sim.frames: {equals: 12}
    sim.objects: {equals: 8}
    sim.valid_fraction: {min: 0.5122, max: 0.80, measured: 0.6402}
    sim.gt_points: {min: 8.664e+05, max: 1353000, measured: 1082965}
    sim.spatial_objects: {equals: 34}
  files:
    - recording/Depth Long Throw_lut.bin
    - recording/Depth Long Throw_extrinsics.txt
    - recording/Depth Long Throw_rig2world.txt
    - recording/Depth Long Throw.tar
    - spatial_mesh.obj
    - ground_truth/scene.obj
    - ground_truth/scene.pcd
    - ground_truth/robot_pose.yaml
    - ground_truth/objects.yaml
