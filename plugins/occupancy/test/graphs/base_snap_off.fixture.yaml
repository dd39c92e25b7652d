# Without the snap the half of the floor a millimetre above z = 0 also fills the layer above it: 400 floor voxels,
# 200 above them, and the object's.
graph: base_snap.yaml
expect:
  metrics:
    read.points: {equals: 601}
    build.occupied: {equals: 601}
