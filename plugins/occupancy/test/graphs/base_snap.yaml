cellmap: 1
description: >
  A floor on the base frame's xy plane, a face of the 5 cm voxels: a 1 m square of 5 cm cells, each with a point
  1 mm below z = 0 and, in the half x < 0.5 m, another 1 mm above (a floor fit a millimetre off), and one point of
  an object 2 cm above the floor. occupancy.build's base_snap puts the points just above the plane in the voxels
  below it.
params:
  base_snap: 0
  mode: mark
nodes:
  - id: read
    type: io.read_cloud
    params: {path: floor_on_face.xyz, frame: base_link}
  - id: build
    type: occupancy.build
    params: {mode: "${mode}", leaf: 0.05, base_snap: "${base_snap}"}
    inputs: {cloud: read.cloud}
