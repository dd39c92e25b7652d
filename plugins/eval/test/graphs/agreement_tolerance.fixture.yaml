# As agreement.fixture.yaml at tolerance 0 and 3: at 0 only the 60 shared voxels agree; at 3 the lone voxel,
# 3 voxels from the block, does too.
graph: agreement_tolerance.yaml
expect:
  metrics:
    same.map_disagreeing: {equals: 12}
    same.reference_disagreeing: {equals: 13}
    same.map_agreeing_share: {near: 0.8333333333333334, tol: 1.0e-12}
    three.reference_disagreeing: {equals: 0}
    three.reference_agreeing_share: {near: 1.0, tol: 1.0e-12}
