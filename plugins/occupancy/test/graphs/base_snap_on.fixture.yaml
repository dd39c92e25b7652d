# With base_snap 4 mm the 200 points just above the plane go to the voxels below it: the floor is one layer, and the
# object 2 cm up keeps its voxel.
graph: base_snap.yaml
set: {base_snap: 0.004}
expect:
  metrics:
    build.base_snapped: {equals: 200}
    build.occupied: {equals: 401}
