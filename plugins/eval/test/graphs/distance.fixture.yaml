graph: distance.yaml
expect:
  metrics:
    dist.mean: {min: 0.003, max: 0.012}
    dist.p50: {min: 0.002, max: 0.012}
    dist.overlap_fraction: {min: 0.999, max: 1.0}
    ref.translation_mm: {near: 0.0, tol: 1.0e-6}
    ref.rotation_deg: {near: 0.0, tol: 1.0e-4}
  files: [histogram.csv]
