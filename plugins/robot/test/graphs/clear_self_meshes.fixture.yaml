graph: clear_self_meshes.yaml
# Every voxel around the robot occupied; eval.voxels' robot_inside (ray parity, apart from the kit's test)
# counts the voxels with a point inside the robot's true shapes. Before robot.clear_self: measured 202 (UR5)
# and 250 (Panda), which shows the count can fail; after: none.
expect:
  metrics:
    ur5.triangles: {equals: 95694}
    panda.triangles: {equals: 134924}
    ur5_block.occupied: {equals: 14008}
    panda_block.occupied: {equals: 11476}
    ur5_before.robot_inside: {min: 190, max: 215, measured: 202}
    panda_before.robot_inside: {min: 235, max: 265, measured: 250}
    ur5_after.robot_inside: {equals: 0}
    panda_after.robot_inside: {equals: 0}
