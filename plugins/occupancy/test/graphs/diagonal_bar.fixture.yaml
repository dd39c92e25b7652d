graph: diagonal_bar.yaml
expect:
  metrics:
    build.occupied: {equals: 32}
    build.free: {equals: 0}
    pad.resolution: {near: 0.025, tol: 1.0e-12}
    pad.added_1: {equals: 864}
    pad.occupied: {equals: 1120}     # 32 x 8 coarse cells + the 864 padding voxels
  files: [bar_padded.bt, bar_padded.ot, run-report.json]
