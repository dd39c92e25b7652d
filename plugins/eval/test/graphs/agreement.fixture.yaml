# ../data/block.bt: a 6x4x3 block of 5 cm voxels (72, 30 leaves: six are pruned 2x2x2 blocks);
# ../data/block_shifted.bt: the block one voxel further in x plus a lone voxel 3 voxels from it (73, 45 leaves).
# By hand: 5x4x3 = 60 voxels are in both; within one voxel every block voxel agrees, and every shifted one but
# the lone voxel.
graph: ../../graphs/map_agreement.yaml
set:
  map: ../data/block.bt
  reference: ../data/block_shifted.bt
expect:
  metrics:
    read_map.leaves: {equals: 30}
    read_reference.leaves: {equals: 45}
    agreement.map_voxels: {equals: 72}
    agreement.reference_voxels: {equals: 73}
    agreement.equal_voxels: {equals: 60}
    agreement.map_agreeing_share: {near: 1.0, tol: 1.0e-12}
    agreement.reference_agreeing_share: {near: 0.9863013698630136, tol: 1.0e-12}    # 72 / 73
    agreement.map_equal_share: {near: 0.8333333333333334, tol: 1.0e-12}            # 60 / 72
    agreement.reference_equal_share: {near: 0.821917808219178, tol: 1.0e-12}        # 60 / 73
    agreement.map_disagreeing: {equals: 0}
    agreement.reference_disagreeing: {equals: 1}
    agreement.resolution: {near: 0.05, tol: 1.0e-12}
  files: [run-report.json]
