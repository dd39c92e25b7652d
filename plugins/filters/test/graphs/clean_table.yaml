cellmap: 1
description: The paper's cleaning chain on PCL's real table scene; the table is found and the mug's base projected onto it.
params:
  data: ../../../../tests/data
  cloud: ${data}/clouds/pcl-test/table_scene_mug_stereo_textured.pcd
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${cloud}"}
  - id: crop
    type: filter.crop
    params: {shape: sphere, center: [0, 0, 0], radius: 1.6}
    inputs: {cloud: read.cloud}
  - id: voxel
    type: filter.voxel_grid
    params: {leaf: 0.005}
    inputs: {cloud: crop.cloud}
  - id: outliers
    type: filter.radius_outlier
    params: {radius: 0.02, min_neighbors: 9}
    inputs: {cloud: voxel.cloud}
  - id: stat
    type: filter.statistical_outlier
    params: {mean_k: 20, std_mul: 2.0}
    inputs: {cloud: outliers.cloud}
  - id: smooth
    type: filter.mls
    params: {radius: 0.02}
    inputs: {cloud: stat.cloud}
  - id: planes
    type: filter.planes
    params: {max_planes: 2, distance: 0.01, min_inliers: 2000}
    inputs: {cloud: smooth.cloud}
  - id: zup
    type: filter.transform
    params: {preset: z_up_to_y_up}
    inputs: {cloud: planes.cloud}
  - id: merge
    type: filter.merge
    inputs: {clouds: [zup.cloud, planes.cloud]}
  - id: write
    type: io.write_cloud
    params: {path: clean.pcd}
    inputs: {cloud: planes.cloud}
