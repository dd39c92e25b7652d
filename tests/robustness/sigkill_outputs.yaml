cellmap: 1
description: >
  The SIGKILL test's run: a room mesh sampled into a few million points, written four ways (ascii and binary PCD,
  ascii PLY, XYZ) plus a voxel-filtered copy, so the outputs are large and the write phase long.
params:
  seed: 1
  count: 2000000
nodes:
  - id: read
    type: io.read_mesh
    params: {path: ../../plugins/mapping/test/graphs/box_room.obj}
  - id: sample
    type: mapping.mesh_sampler
    inputs: {mesh: read.mesh}
    params: {count: "${count}", seed: "${seed}", normals: face}
  - id: pcd_ascii
    type: io.write_cloud
    inputs: {cloud: sample.cloud}
    params: {path: cloud_ascii.pcd, encoding: ascii}
  - id: pcd_binary
    type: io.write_cloud
    inputs: {cloud: sample.cloud}
    params: {path: cloud_binary.pcd, encoding: binary}
  - id: ply
    type: io.write_cloud
    inputs: {cloud: sample.cloud}
    params: {path: cloud.ply, encoding: ascii}
  - id: xyz
    type: io.write_cloud
    inputs: {cloud: sample.cloud}
    params: {path: nested/cloud.xyz}
  - id: voxel
    type: filter.voxel_grid
    inputs: {cloud: sample.cloud}
    params: {leaf: 0.02}
  - id: voxel_write
    type: io.write_cloud
    inputs: {cloud: voxel.cloud}
    params: {path: voxel.pcd, encoding: binary_compressed}
