graph: distance.yaml
expect:
  metrics:
    dist.mean: {min: 0.0080, max: 0.0120, measured: 0.00999}
    dist.p50: {min: 0.0075, max: 0.0113, measured: 0.00938}
    dist.overlap_fraction: {min: 0.999, max: 1.0, measured: 1.0}
    # truth_offset.yaml: (3, 4, 0) mm and 1 degree, by hand.
    ref.translation_mm: {near: 5.0, tol: 1.0e-6}
    ref.rotation_deg: {near: 1.0, tol: 1.0e-6}
    ref.dx_mm: {near: -3.0, tol: 1.0e-6}
  files: [histogram.csv]
